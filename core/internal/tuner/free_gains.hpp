#pragma once
// The map from what an optimizer searches to what a controller gets: the free (searched)
// parameters in search coordinates to the controller's full parameter vector in natural units,
// the fixed ones in place. Plain data (FreeGainLayout) describes it, so that every process of a
// run rebuilds the same map; FreeGainMap is the one implementation of it.
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tuner/controller.hpp"
#include "tuner/export.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/parameter.hpp"
#include "tuner/search_space.hpp"

namespace tuner {

// A starting candidate given in natural units, and the search row it became. log10 and 10^x do
// not round-trip (for |log10 v| > 0.4 the search grid is coarser than v), and a warm start must
// simulate the gains it was given, not their neighbour: this row expands to exactly `natural`.
struct PinnedRow {
  std::vector<double> search;   // the free values as the optimizer sees them
  std::vector<double> natural;  // the free values they stand for
};

struct FreeGainLayout {
  ParameterList parameters;       // every controller parameter, with the scale it is searched on
  std::vector<double> values;     // every parameter's value when not searched: default or fixed
  std::vector<std::size_t> free;  // the searched ones, ascending indices into `parameters`
  Box box;                        // of the free ones, in natural units
  std::vector<PinnedRow> pinned;  // filled by FreeGainMap::pin
};

class TUNER_CORE_EXPORT FreeGainMap {
 public:
  FreeGainMap() = default;
  // Throws UsageError naming `where` for sizes that disagree, a free index out of range or
  // repeated, no free parameter, or a log-scale dimension whose box is not positive.
  FreeGainMap(FreeGainLayout layout, const std::string& where);

  const FreeGainLayout& layout() const { return layout_; }
  const SearchSpace& space() const { return space_; }
  // Every parameter free and none on a log scale: expand() is the identity.
  bool is_identity() const;

  // Free values in search coordinates to the full vector in natural units; throws
  // std::invalid_argument for a vector that is not one value per free parameter.
  std::vector<double> expand(std::span<const double> free_values) const;
  // The free values of a starting candidate, in natural units, to search coordinates; from then
  // on expand() maps exactly those search values back to exactly these natural ones.
  std::vector<double> pin(std::span<const double> natural_free_values);

 private:
  FreeGainLayout layout_;
  SearchSpace space_;
};

// A controller factory over the free parameters only (parameters() lists them), expanding each
// candidate with `map` before `inner` creates the controller.
TUNER_CORE_EXPORT std::shared_ptr<const ControllerFactory> restrict_to_free(
    std::shared_ptr<const ControllerFactory> inner, FreeGainMap map);

}  // namespace tuner
