# Shared by the SDK test scripts: run a command as a user with only the install prefix would.

# sdk_run(OUT var COMMAND cmd args...): runs cmd with LD_LIBRARY_PATH and TUNER_PLUGIN_PATH
# unset; fails the test, showing the command and its output, unless it exits 0.
function(sdk_run)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "OUT" "COMMAND")
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH --unset=TUNER_PLUGIN_PATH
            ${arg_COMMAND}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(JOIN arg_COMMAND " " shown)
    message(FATAL_ERROR "exit ${rc}: ${shown}\n--- stdout\n${out}\n--- stderr\n${err}")
  endif()
  if(arg_OUT)
    set(${arg_OUT} "${out}" PARENT_SCOPE)
  endif()
endfunction()

# sdk_find_plugin(JSON listing NAME name KIND kind OUT var): the index of that plugin in the
# "plugins" array of `tuner plugins --json`, or fails the test listing what was found.
function(sdk_find_plugin)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "JSON;NAME;KIND;OUT" "")
  string(JSON count LENGTH "${arg_JSON}" plugins)
  set(found "")
  if(count GREATER 0)
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      string(JSON name GET "${arg_JSON}" plugins ${i} name)
      string(JSON kind GET "${arg_JSON}" plugins ${i} kind)
      if(name STREQUAL arg_NAME AND kind STREQUAL arg_KIND)
        set(${arg_OUT} ${i} PARENT_SCOPE)
        return()
      endif()
      list(APPEND found "${kind} ${name}")
    endforeach()
  endif()
  message(FATAL_ERROR "${arg_KIND} '${arg_NAME}' is not listed (found: ${found})")
endfunction()

# sdk_expect(actual expected what): fails the test unless the two strings are equal.
function(sdk_expect actual expected what)
  if(NOT "${actual}" STREQUAL "${expected}")
    message(FATAL_ERROR "${what}: '${actual}', expected '${expected}'")
  endif()
endfunction()
