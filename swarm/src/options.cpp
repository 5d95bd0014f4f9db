#include <cmath>

#include "tuner/format.hpp"
#include "tuner/swarm/bounds.hpp"
#include "tuner/swarm/options.hpp"

namespace tuner::swarm {

void check_setup(const OptimizerSetup& setup, std::string_view optimizer) {
  const std::string where(optimizer);
  if (setup.population < 2)
    throw UsageError(where + ": population " + std::to_string(setup.population) +
                     " is too small (at least 2)");
  if (setup.iterations < 1)
    throw UsageError(where + ": iterations must be at least 1, got " +
                     std::to_string(setup.iterations));
  check_box(setup.box, optimizer);
  const Batch& initial = setup.initial;
  if (initial.size() > setup.population)
    throw UsageError(where + ": the warm start holds " + std::to_string(initial.size()) +
                     " candidates, more than the population of " +
                     std::to_string(setup.population));
  if (initial.size() > 0 && initial.dim() != setup.box.dim())
    throw UsageError(where + ": the warm start has " + std::to_string(initial.dim()) +
                     " values per candidate for a box of " + std::to_string(setup.box.dim()) +
                     " dimensions");
  for (std::size_t i = 0; i < initial.size(); ++i)
    for (std::size_t j = 0; j < setup.box.dim(); ++j)
      if (!(initial.row(i)[j] >= setup.box.lower[j] && initial.row(i)[j] <= setup.box.upper[j]))
        throw UsageError(where + ": warm-start candidate " + std::to_string(i) + " has " +
                         format_number(initial.row(i)[j]) + " outside [" +
                         format_number(setup.box.lower[j]) + ", " +
                         format_number(setup.box.upper[j]) + "] in dimension " + std::to_string(j));
}

}  // namespace tuner::swarm
