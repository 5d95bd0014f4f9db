# Installs the CMake package that out-of-tree plugins build against: tunerConfig.cmake,
# tunerConfigVersion.cmake, the exported tuner::core target and the tuner_add_plugin helper.
include(CMakePackageConfigHelpers)

set(TUNER_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tuner)
set(TUNER_BOOST_MIN_VERSION 1.74)
set(TUNER_EIGEN_MIN_VERSION 3.4)

install(EXPORT tunerTargets NAMESPACE tuner:: DESTINATION ${TUNER_PACKAGE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tunerConfig.cmake.in
  ${PROJECT_BINARY_DIR}/tunerConfig.cmake
  INSTALL_DESTINATION ${TUNER_PACKAGE_DIR}
  PATH_VARS CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_BINDIR TUNER_PLUGIN_SUBDIR)
# While the version is 0.x a minor release may change the sources a plugin compiles against;
# whether a built plugin still loads is decided by the API version, not by this file.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tunerConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)

install(FILES
  ${PROJECT_BINARY_DIR}/tunerConfig.cmake
  ${PROJECT_BINARY_DIR}/tunerConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/TunerPlugin.cmake
  DESTINATION ${TUNER_PACKAGE_DIR})
