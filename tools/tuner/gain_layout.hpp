#pragma once
// The tuner's search space: which controller parameters are searched, in which box, and which are
// held fixed. The optimizer sees only the free ones, in search coordinates (log10 for a log-scale
// parameter: tuner/search_space.hpp); the controller always gets the full vector in natural units.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tuner/controller.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/search_space.hpp"

namespace tuner::app {

struct BoundSetting {
  std::string name;
  double lower = 0.0, upper = 0.0;
  std::string where;
};
struct FixSetting {
  std::string name;
  double value = 0.0;
  std::string where;
};

struct ScaleSetting {
  std::string name;
  ParameterScale scale = ParameterScale::linear;
  std::string where;
};

// "NAME=linear" or "NAME=log" (--scale); throws UsageError naming `where`.
ScaleSetting parse_scale_setting(const std::string& text, const std::string& where);

// Throws RunError naming `controller` when the plugin declares a log-scale parameter whose lower
// bound is not > 0.
void check_declared_scales(const ParameterList& params, const std::string& controller);

// The controller's parameters with the scales --scale asks for (the paper's uniform search of a
// gain the plugin declares log-scale, say); throws UsageError for an unknown name, or a log
// scale on a default box that is not positive and no --bounds for it.
ParameterList with_scales(ParameterList params, const std::vector<ScaleSetting>& scales,
                          const std::vector<BoundSetting>& bounds);

class GainLayout {
 public:
  // Throws UsageError for an unknown name, inverted or empty bounds, non-positive bounds of a
  // log-scale parameter, a parameter both bounded and fixed, or every parameter fixed
  // (`controller` names the source of a non-positive log-scale box that no --bounds gave).
  GainLayout(const ParameterList& params, const std::vector<BoundSetting>& bounds,
             const std::vector<FixSetting>& fixed, const std::string& controller = "controller");

  // The box the optimizer searches (search coordinates).
  const Box& box() const { return space_.search_box(); }
  // The same box in natural units.
  const Box& natural_box() const { return space_.natural_box(); }
  const SearchSpace& space() const { return space_; }
  const ParameterList& all() const { return params_; }
  const std::vector<std::size_t>& free_indices() const { return free_; }
  // Free values in search coordinates to the full vector in natural units.
  std::vector<double> expand(std::span<const double> free_values) const;
  // The free values of a starting candidate, in natural units: returns them in search
  // coordinates, and from then on expand() maps exactly those search values back to exactly these
  // natural ones. log10 and 10^x do not round-trip (for |log10 v| > 0.4 the search grid is coarser
  // than v's), and a warm start must simulate the gains it was given, not their neighbour.
  std::vector<double> pin(std::span<const double> natural_free_values);

 private:
  ParameterList params_;
  std::vector<std::size_t> free_;
  std::vector<double> full_;  // defaults with fixed values in place
  SearchSpace space_;
  // pin(): search rows and the natural rows they stand for; a handful, compared per episode.
  std::vector<std::pair<std::vector<double>, std::vector<double>>> pinned_;
};

// A controller factory over the free parameters only, expanding them to the full vector.
std::shared_ptr<const ControllerFactory> restrict_to_free(
    std::shared_ptr<const ControllerFactory> inner, const GainLayout& layout);

}  // namespace tuner::app
