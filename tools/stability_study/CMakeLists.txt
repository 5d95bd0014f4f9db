# stability_study: the sign study of the summed ISMC law (docs/controllers.md). Links the twsb
# plant's sources directly: the study needs the exact model, not a plugin loaded at run time.
add_executable(stability_study stability_study.cpp)
target_include_directories(stability_study PRIVATE ${PROJECT_SOURCE_DIR}/plugins/twsb)
target_link_libraries(stability_study PRIVATE tuner::core tuner::control Eigen3::Eigen CLI11::CLI11
  twsb_model)
