#pragma once
// The bundled optimizers, for tests that hold for every one of them.
#include <memory>
#include <ostream>
#include <string>

#include "cmaes/cmaes.hpp"
#include "cs/cs.hpp"
#include "de/de.hpp"
#include "mcs/mcs.hpp"
#include "mpso/mpso.hpp"
#include "pso/pso.hpp"
#include "random/random_search.hpp"

namespace tuner::optimizers::testing {

struct OptimizerCase {
  std::string name;
  std::shared_ptr<const OptimizerFactory> factory;
  std::size_t min_population = 2;  // the smallest population create() accepts
  // False for an optimizer whose batches may grow during a run (CMA-ES's IPOP restarts): its
  // factory's evaluation counts then hold only until the first restart.
  bool fixed_batch = true;
  // Honours OptimizerSetup::initial (the warm start) as the first rows of its first batch.
  bool warm_start = false;
};

inline std::ostream& operator<<(std::ostream& out, const OptimizerCase& c) { return out << c.name; }

inline std::vector<OptimizerCase> all_optimizers() {
  return {{"mpso", std::make_shared<MpsoFactory>()},
          {"mcs", std::make_shared<McsFactory>()},
          {"pso", std::make_shared<PsoFactory>()},
          {"cs", std::make_shared<CsFactory>()},
          {"cmaes", std::make_shared<CmaesFactory>(), 2, false, true},
          {"de", std::make_shared<DeFactory>(), kDeMinPopulation, true, true},
          {"random", std::make_shared<RandomSearchFactory>(), 2, true, true}};
}

inline std::string case_name(const ::testing::TestParamInfo<OptimizerCase>& info) {
  return info.param.name;
}

}  // namespace tuner::optimizers::testing
