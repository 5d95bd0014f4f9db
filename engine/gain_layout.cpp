#include "gain_layout.hpp"

#include <algorithm>
#include <cmath>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

namespace {
std::size_t index_of(const ParameterList& params, const std::string& name,
                     const std::string& where) {
  const auto i = find_parameter(params, name);
  if (!i)
    throw UsageError(where + ": the controller has no parameter '" + name +
                     "' (it has: " + parameter_names(params) + ")");
  return *i;
}
}  // namespace

ScaleSetting parse_scale_setting(const std::string& text, const std::string& where) {
  const auto [name, value] = split_assignment(text, where);
  if (value != "linear" && value != "log")
    throw UsageError(where + ": scale '" + value + "' of " + name + " is neither linear nor log");
  return {name, value == "log" ? ParameterScale::log : ParameterScale::linear, where};
}

void check_declared_scales(const ParameterList& params, const std::string& controller) {
  for (const ParameterSpec& p : params)
    if (p.scale == ParameterScale::log && !(p.lower > 0.0))
      throw RunError(controller + ": parameter " + p.name +
                     " is declared log-scale but its lower bound " + format_number(p.lower) +
                     " is not > 0 (a log-scale box must be positive)");
}

ParameterList with_scales(ParameterList params, const std::vector<ScaleSetting>& scales,
                          const std::vector<BoundSetting>& bounds) {
  for (const ScaleSetting& s : scales) {
    ParameterSpec& p = params[index_of(params, s.name, s.where)];
    p.scale = s.scale;
    const bool bounded =
        std::ranges::any_of(bounds, [&](const auto& b) { return b.name == s.name; });
    if (s.scale == ParameterScale::log && !bounded && !(p.lower > 0.0))
      throw UsageError(s.where + ": the default box of " + s.name + " [" + format_number(p.lower) +
                       ", " + format_number(p.upper) +
                       "] is not positive, as a log scale needs; give --bounds " + s.name +
                       "=LO:HI with LO > 0");
  }
  return params;
}

GainLayout::GainLayout(const ParameterList& params, const std::vector<BoundSetting>& bounds,
                       const std::vector<FixSetting>& fixed, const std::string& controller) {
  FreeGainLayout layout{params, default_values(params), {}, {}, {}};
  std::vector<double> lower(params.size()), upper(params.size());
  std::vector<bool> is_fixed(params.size(), false);
  for (std::size_t i = 0; i < params.size(); ++i) {
    lower[i] = params[i].lower;
    upper[i] = params[i].upper;
  }
  for (const BoundSetting& b : bounds) {
    const std::size_t i = index_of(params, b.name, b.where);
    if (!std::isfinite(b.lower) || !std::isfinite(b.upper))
      throw UsageError(b.where + ": bounds of " + b.name + " must be finite");
    if (!(b.lower < b.upper))
      throw UsageError(b.where + ": bounds of " + b.name + " [" + format_number(b.lower) + ", " +
                       format_number(b.upper) +
                       "] are empty or inverted (lower must be below upper; use --fix to hold a "
                       "parameter)");
    // -1e308:1e308 is finite at both ends, but the optimizers scale by upper - lower.
    if (!std::isfinite(b.upper - b.lower))
      throw UsageError(b.where + ": bounds of " + b.name + " [" + format_number(b.lower) + ", " +
                       format_number(b.upper) + "] are too wide (upper - lower is not finite)");
    if (params[i].scale == ParameterScale::log && !(b.lower > 0.0))
      throw UsageError(b.where + ": " + b.name + " is searched on a log scale, so its bounds [" +
                       format_number(b.lower) + ", " + format_number(b.upper) +
                       "] must be positive");
    lower[i] = b.lower;
    upper[i] = b.upper;
  }
  for (const FixSetting& f : fixed) {
    const std::size_t i = index_of(params, f.name, f.where);
    if (!std::isfinite(f.value))
      throw UsageError(f.where + ": " + f.name + " = " + format_number(f.value) + " is not finite");
    for (const BoundSetting& b : bounds)
      if (b.name == f.name)
        throw UsageError(f.where + ": " + f.name + " is both fixed and given bounds (" + b.where +
                         ")");
    is_fixed[i] = true;
    layout.values[i] = f.value;
  }
  for (std::size_t i = 0; i < params.size(); ++i)
    if (!is_fixed[i]) {
      layout.free.push_back(i);
      layout.box.lower.push_back(lower[i]);
      layout.box.upper.push_back(upper[i]);
    }
  if (layout.free.empty())
    throw UsageError("--fix: every controller parameter is fixed; nothing to tune");
  map_ = FreeGainMap(std::move(layout), controller);
}

}  // namespace tuner::app
