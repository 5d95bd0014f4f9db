# The installed tuner, with no option and no environment, lists every bundled plugin from the
# installed plugin folder (not from the build tree), each with its parameters.
include(${CMAKE_CURRENT_LIST_DIR}/sdk_common.cmake)

sdk_run(OUT listing COMMAND ${SDK_PREFIX}/bin/tuner plugins --json)
string(JSON warnings LENGTH "${listing}" warnings)
sdk_expect("${warnings}" 0 "warnings of the installed tuner")
foreach(plugin plant:twsb plant:cartpole plant:dc-motor plant:double-cartpole
        controller:state-feedback controller:lqr controller:ismc
        controller:mismc optimizer:mpso optimizer:mcs optimizer:pso optimizer:cs
        optimizer:cmaes optimizer:de optimizer:random)
  string(REPLACE ":" ";" plugin ${plugin})
  list(GET plugin 0 kind)
  list(GET plugin 1 name)
  sdk_find_plugin(JSON "${listing}" NAME ${name} KIND ${kind} OUT i)
  string(JSON path GET "${listing}" plugins ${i} path)
  file(REAL_PATH "${path}" path)
  file(REAL_PATH "${SDK_PREFIX}/${SDK_LIBDIR}/tuner/plugins/tuner-${name}.so" expected)
  sdk_expect("${path}" "${expected}" "path of ${name}")
  string(JSON params LENGTH "${listing}" plugins ${i} parameters)
  # Uniform random search is the one bundled plugin without a parameter.
  if(params EQUAL 0 AND NOT name STREQUAL "random")
    message(FATAL_ERROR "${name} lists no parameters")
  endif()
endforeach()
