#pragma once
// The tuner's search space: which controller parameters are searched, in which box, and which are
// held fixed. The optimizer sees only the free ones, in search coordinates (log10 for a log-scale
// parameter: tuner/search_space.hpp); the controller always gets the full vector in natural units.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tuner/controller.hpp"
#include "tuner/free_gains.hpp"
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

// The search space the command line asks for, checked with the source of every setting; the
// expansion itself is core's FreeGainMap, which the problem description carries.
class GainLayout {
 public:
  // Throws UsageError for an unknown name, inverted or empty bounds, non-positive bounds of a
  // log-scale parameter, a parameter both bounded and fixed, or every parameter fixed
  // (`controller` names the source of a non-positive log-scale box that no --bounds gave).
  GainLayout(const ParameterList& params, const std::vector<BoundSetting>& bounds,
             const std::vector<FixSetting>& fixed, const std::string& controller = "controller");
  // A layout a problem description recorded.
  explicit GainLayout(FreeGainMap map) : map_(std::move(map)) {}

  // The box the optimizer searches (search coordinates).
  const Box& box() const { return map_.space().search_box(); }
  // The same box in natural units.
  const Box& natural_box() const { return map_.space().natural_box(); }
  const SearchSpace& space() const { return map_.space(); }
  const ParameterList& all() const { return map_.layout().parameters; }
  const std::vector<std::size_t>& free_indices() const { return map_.layout().free; }
  const FreeGainMap& map() const { return map_; }
  // Free values in search coordinates to the full vector in natural units.
  std::vector<double> expand(std::span<const double> free_values) const {
    return map_.expand(free_values);
  }
  // FreeGainMap::pin: a starting candidate in natural units to the search row that expands to
  // exactly it.
  std::vector<double> pin(std::span<const double> natural_free_values) {
    return map_.pin(natural_free_values);
  }

 private:
  FreeGainMap map_;
};

}  // namespace tuner::app
