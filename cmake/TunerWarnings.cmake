# tuner_warnings(target): the warnings the engine's own code is built with. Core, its support
# libraries and every plugin built in this tree use the same ones (tuner_add_plugin), so a plugin
# is held to the bar of the code it links.
function(tuner_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  endif()
endfunction()
