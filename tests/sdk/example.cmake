# One example of examples/ (or the plant in tests/sdk/six_state_plant) built out of tree against
# the installed prefix only, listed by the installed tuner and used in a short tuning run.
include(${CMAKE_CURRENT_LIST_DIR}/sdk_common.cmake)

get_filename_component(example ${SDK_EXAMPLE_SOURCE} NAME)
set(build ${SDK_WORK}/${example})
file(REMOVE_RECURSE ${build})

# What each example is and how it is tuned: the bundled mcs tunes the pid controller, the
# random-search optimizer tunes the bundled state-feedback controller.
if(example STREQUAL "pid_controller")
  set(kind controller)
  set(name pid)
  set(tune --controller pid --optimizer mcs)
elseif(example STREQUAL "random_search")
  set(kind optimizer)
  set(name random-search)
  set(tune --controller state-feedback --optimizer random-search)
elseif(example STREQUAL "mass_spring_damper")
  set(kind plant)
  set(name mass-spring-damper)
  set(states x x_dot)
  set(units m m/s)
  set(terminal x_max)
elseif(example STREQUAL "six_state_plant")  # tests/sdk/six_state_plant: a plant of 6 states
  set(kind plant)
  set(name three-mass-chain)
  set(states x1 x1_dot x2 x2_dot x3 x3_dot)
  set(units m m/s m m/s m m/s)
  set(terminal x_max)
else()
  message(FATAL_ERROR "no test plan for example '${example}'")
endif()

sdk_run(COMMAND ${CMAKE_COMMAND} -S ${SDK_EXAMPLE_SOURCE} -B ${build} -G ${SDK_GENERATOR}
        -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${SDK_CXX_COMPILER}
        -DCMAKE_PREFIX_PATH=${SDK_PREFIX})
# The package must come from the prefix, not from some other tuner on the machine.
file(STRINGS ${build}/CMakeCache.txt tuner_dir REGEX "^tuner_DIR:")
file(REAL_PATH "${SDK_PREFIX}/${SDK_LIBDIR}/cmake/tuner" expected_dir)
sdk_expect("${tuner_dir}" "tuner_DIR:PATH=${expected_dir}" "the tuner package found")
sdk_run(COMMAND ${CMAKE_COMMAND} --build ${build})

# Listed by the installed tuner, from the example's build folder, with its parameters.
sdk_run(OUT text COMMAND ${SDK_PREFIX}/bin/tuner plugins --plugin-dir ${build})
string(FIND "${text}" "  ${name} 1.0.0 (API " at)
if(at EQUAL -1)
  message(FATAL_ERROR "tuner plugins does not list ${name}:\n${text}")
endif()
sdk_run(OUT listing COMMAND ${SDK_PREFIX}/bin/tuner plugins --json --plugin-dir ${build})
sdk_find_plugin(JSON "${listing}" NAME ${name} KIND ${kind} OUT i)
string(JSON path GET "${listing}" plugins ${i} path)
file(REAL_PATH "${build}/tuner-${name}.so" expected)
sdk_expect("${path}" "${expected}" "path of ${name}")
string(JSON error ERROR_VARIABLE no_error GET "${listing}" plugins ${i} error)
if(NOT no_error)
  message(FATAL_ERROR "${name} could not be created: ${error}")
endif()

# A plant: its shape as the installed tuner lists it (its states with their units and the
# terminal limit), then tuned by the bundled controllers for any plant: lqr and state-feedback
# each complete a short run whose best episode completes (stays inside the terminal condition),
# with one gain per state for state-feedback and one weight per state and r for lqr.
function(check_plant listing i name states units terminal)
  list(LENGTH states n)
  string(JSON dimension GET "${listing}" plugins ${i} shape dimension)
  sdk_expect("${dimension}" ${n} "dimension of ${name}")
  math(EXPR last "${n} - 1")
  foreach(k RANGE ${last})
    list(GET states ${k} want_name)
    list(GET units ${k} want_unit)
    string(JSON got_name GET "${listing}" plugins ${i} shape states ${k} name)
    string(JSON got_unit GET "${listing}" plugins ${i} shape states ${k} unit)
    sdk_expect("${got_name} [${got_unit}]" "${want_name} [${want_unit}]" "state ${k} of ${name}")
  endforeach()
  string(JSON got_terminal GET "${listing}" plugins ${i} shape terminal limit_parameter)
  sdk_expect("${got_terminal}" "${terminal}" "terminal limit of ${name}")
  math(EXPR lqr_gains "${n} + 1")
  foreach(controller_gains lqr:${lqr_gains} state-feedback:${n})
    string(REPLACE ":" ";" pair ${controller_gains})
    list(GET pair 0 controller)
    list(GET pair 1 expected_gains)
    set(report ${build}/${controller}.json)
    sdk_run(COMMAND ${SDK_PREFIX}/bin/tuner --plugin-dir ${build} --plant ${name}
            --controller ${controller} --max-evaluations 200 --threads 2 --quiet
            --report ${report})
    file(READ ${report} report_json)
    string(JSON status GET "${report_json}" status)
    sdk_expect("${status}" completed "status of ${controller} on ${name}")
    string(JSON best_status GET "${report_json}" result metrics step status)
    sdk_expect("${best_status}" completed "${controller}'s best episode on ${name}")
    string(JSON n_gains LENGTH "${report_json}" result best gains)
    sdk_expect("${n_gains}" ${expected_gains} "gains of ${controller} on the ${n}-state ${name}")
  endforeach()
endfunction()

# A plant with lanes (examples/mass_spring_damper): state-feedback runs on them, and since each
# lane does the scalar step's operations, the run gives the bits of the same run with --lanes off.
function(check_plant_lanes name)
  foreach(lanes on off)
    set(report ${build}/lanes_${lanes}.json)
    sdk_run(COMMAND ${SDK_PREFIX}/bin/tuner --plugin-dir ${build} --plant ${name}
            --controller state-feedback --max-evaluations 200 --threads 2 --quiet
            --lanes ${lanes} --report ${report})
    file(READ ${report} report_json)
    string(JSON used GET "${report_json}" lanes used)
    string(JSON cost_${lanes} GET "${report_json}" result best cost)
    set(used_${lanes} ${used})
  endforeach()
  sdk_expect("${used_on}" ON "lanes.used of state-feedback on ${name}")
  sdk_expect("${used_off}" OFF "lanes.used with --lanes off")
  sdk_expect("${cost_on}" "${cost_off}" "the best cost on lanes and on the scalar path")
endfunction()

if(kind STREQUAL "plant")
  check_plant("${listing}" ${i} ${name} "${states}" "${units}" ${terminal})
  if(example STREQUAL "mass_spring_damper")
    check_plant_lanes(${name})
  endif()
  return()
endif()

# A short tuning run: it completes and the best candidate stays up with no plugin fault.
set(report ${build}/r.json)
sdk_run(COMMAND ${SDK_PREFIX}/bin/tuner --plugin-dir ${build} ${tune} --max-evaluations 200
        --threads 2 --quiet --report ${report})
if(NOT EXISTS ${report})
  message(FATAL_ERROR "no report at ${report}")
endif()
file(READ ${report} report_json)
string(JSON status GET "${report_json}" status)
sdk_expect("${status}" completed "status of the tuning run")
string(JSON evaluations GET "${report_json}" evaluations)
if(evaluations LESS 20 OR evaluations GREATER 200)
  message(FATAL_ERROR "the tuning run spent ${evaluations} evaluations of a budget of 200")
endif()
string(JSON failed GET "${report_json}" failed_episodes)
sdk_expect("${failed}" 0 "failed episodes of the tuning run")
string(JSON best_status GET "${report_json}" result metrics step status)
sdk_expect("${best_status}" completed "the best candidate's step episode")
if(example STREQUAL "pid_controller")  # pid's lanes beside twsb's
  string(JSON used GET "${report_json}" lanes used)
  sdk_expect("${used}" ON "lanes.used of pid on twsb")
endif()
sdk_find_plugin(JSON "${report_json}" NAME ${name} KIND ${kind} OUT i)
string(JSON path GET "${report_json}" plugins ${i} path)
sdk_expect("${path}" "${expected}" "path of ${name} in the report")
