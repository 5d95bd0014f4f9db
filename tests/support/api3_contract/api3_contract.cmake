# tuner_plants_link(TARGET): links a test executable that compiles the bundled plants' sources.
# With the core at API 3, to tuner::core; before it lands, to a copy of the API 3 contract's
# headers and Plant defaults with the few API-independent core sources they use (README.md here).
if(TUNER_API_VERSION LESS 3 AND NOT TARGET api3_contract)
  set(contract ${PROJECT_SOURCE_DIR}/tests/support/api3_contract)
  add_library(api3_contract STATIC ${contract}/plant.cpp ${contract}/plugin_factory.cpp
    ${PROJECT_SOURCE_DIR}/core/src/parameter.cpp ${PROJECT_SOURCE_DIR}/core/src/format.cpp)
  target_include_directories(api3_contract BEFORE PUBLIC ${contract})
  target_include_directories(api3_contract PUBLIC ${PROJECT_SOURCE_DIR}/core/include)
endif()

function(tuner_plants_link target)
  if(TUNER_API_VERSION LESS 3)
    target_link_libraries(${target} PRIVATE api3_contract)
  else()
    target_link_libraries(${target} PRIVATE tuner::core)
  endif()
endfunction()
