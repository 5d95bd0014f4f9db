# The optimizer plugins' classes are linked in directly; plugin_load_test.cpp also loads the
# built .so files through the registry.
set(optimizer_dir ${PROJECT_SOURCE_DIR}/optimizers)
tuner_add_gtest(optimizers_test
  random_test.cpp
  levy_test.cpp
  bounds_test.cpp
  schedule_test.cpp
  mpso_test.cpp
  mcs_test.cpp
  cs_test.cpp
  pso_test.cpp
  cmaes_test.cpp
  de_test.cpp
  random_search_test.cpp
  contract_test.cpp
  convergence_test.cpp
  plugin_load_test.cpp
  warm_start_test.cpp
  ${optimizer_dir}/mpso/mpso.cpp
  ${optimizer_dir}/mcs/mcs.cpp
  ${optimizer_dir}/pso/pso.cpp
  ${optimizer_dir}/cs/cs.cpp
  ${optimizer_dir}/cmaes/cmaes.cpp
  ${optimizer_dir}/de/de.cpp
  ${optimizer_dir}/random/random_search.cpp)
target_include_directories(optimizers_test PRIVATE ${optimizer_dir})
target_link_libraries(optimizers_test PRIVATE Eigen3::Eigen)
