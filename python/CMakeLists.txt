# The Python package `tuner`: tuner/*.py and the extension module tuner._engine, which links the
# engine library (tuner_engine). The build tree's copy is build/python/tuner, so
# PYTHONPATH=build/python imports it; `cmake --install` puts it in TUNER_PYTHON_INSTALL_DIR
# under the prefix.
set(TUNER_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
  CACHE STRING "Where the tuner package is installed, under the prefix")
set(TUNER_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(package_dir ${CMAKE_BINARY_DIR}/python/tuner)

# py.typed: the package ships its type hints (PEP 561).
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tuner/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/tuner/py.typed)
foreach(source IN LISTS package_sources)
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()

# pybind11 links with a plain -flto unless CMAKE_INTERPROCEDURAL_OPTIMIZATION is set, and GCC 12
# then warns at every link of the module that it runs its LTO jobs serially. CMake's own IPO
# (-flto=auto, GCC's job count) for the same configurations instead.
include(CheckIPOSupported)
check_ipo_supported(RESULT tuner_python_ipo LANGUAGES CXX)
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(tuner_python MODULE engine_module.cpp)
set_target_properties(tuner_python PROPERTIES
  INTERPROCEDURAL_OPTIMIZATION_RELEASE ${tuner_python_ipo}
  INTERPROCEDURAL_OPTIMIZATION_MINSIZEREL ${tuner_python_ipo}
  INTERPROCEDURAL_OPTIMIZATION_RELWITHDEBINFO ${tuner_python_ipo})
target_link_libraries(tuner_python PRIVATE tuner::engine)
# The engine finds its plugins beside libtuner-core.so (<libdir>/tuner/plugins), so the module
# needs only to load that library: through an RPATH relative to itself, in both trees.
file(RELATIVE_PATH to_libdir /prefix/${TUNER_PYTHON_INSTALL_DIR}/tuner /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(tuner_python PROPERTIES OUTPUT_NAME _engine
  LIBRARY_OUTPUT_DIRECTORY ${package_dir} INSTALL_RPATH "$ORIGIN/${to_libdir}")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(tuner_python PRIVATE -Wall -Wextra)
endif()
# As with the tuner binary: building the module builds every plugin, so it is usable at once.
get_property(TUNER_ALL_PLUGINS GLOBAL PROPERTY TUNER_PLUGINS)
if(TUNER_ALL_PLUGINS)
  add_dependencies(tuner_python ${TUNER_ALL_PLUGINS})
endif()

install(FILES ${package_sources} DESTINATION ${TUNER_PYTHON_INSTALL_DIR}/tuner)
install(TARGETS tuner_python LIBRARY DESTINATION ${TUNER_PYTHON_INSTALL_DIR}/tuner)
