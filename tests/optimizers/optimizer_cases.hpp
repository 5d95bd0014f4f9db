#pragma once
// The four optimizers, for tests that hold for every one of them.
#include <memory>
#include <ostream>
#include <string>

#include "cs/cs.hpp"
#include "mcs/mcs.hpp"
#include "mpso/mpso.hpp"
#include "pso/pso.hpp"

namespace tuner::optimizers::testing {

struct OptimizerCase {
  std::string name;
  std::shared_ptr<const OptimizerFactory> factory;
};

inline std::ostream& operator<<(std::ostream& out, const OptimizerCase& c) { return out << c.name; }

inline std::vector<OptimizerCase> all_optimizers() {
  return {{"mpso", std::make_shared<MpsoFactory>()},
          {"mcs", std::make_shared<McsFactory>()},
          {"pso", std::make_shared<PsoFactory>()},
          {"cs", std::make_shared<CsFactory>()}};
}

inline std::string case_name(const ::testing::TestParamInfo<OptimizerCase>& info) {
  return info.param.name;
}

}  // namespace tuner::optimizers::testing
