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
                       const std::vector<FixSetting>& fixed, const std::string& controller)
    : params_(params), full_(default_values(params)) {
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
    full_[i] = f.value;
  }
  Box natural;
  std::vector<ParameterScale> scales;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < params.size(); ++i)
    if (!is_fixed[i]) {
      free_.push_back(i);
      natural.lower.push_back(lower[i]);
      natural.upper.push_back(upper[i]);
      scales.push_back(params[i].scale);
      names.push_back(params[i].name);
    }
  if (free_.empty())
    throw UsageError("--fix: every controller parameter is fixed; nothing to tune");
  space_ = SearchSpace(natural, std::move(scales), names, controller);
}

std::vector<double> GainLayout::expand(std::span<const double> free_values) const {
  std::vector<double> full = full_;
  for (const auto& [search, natural] : pinned_)
    if (std::ranges::equal(search, free_values)) {
      for (std::size_t j = 0; j < free_.size(); ++j) full[free_[j]] = natural[j];
      return full;
    }
  for (std::size_t j = 0; j < free_.size(); ++j)
    full[free_[j]] = space_.to_natural(j, free_values[j]);
  return full;
}

std::vector<double> GainLayout::pin(std::span<const double> natural_free_values) {
  std::vector<double> search(free_.size());
  space_.to_search(natural_free_values, search);
  if (space_.any_log())
    pinned_.emplace_back(
        search, std::vector<double>(natural_free_values.begin(), natural_free_values.end()));
  return search;
}

namespace {

// The lanes of the inner controller, each lane's free gains expanded to every gain.
class FreeGainsLanes final : public ControllerLanes {
 public:
  FreeGainsLanes(std::unique_ptr<ControllerLanes> inner, const GainLayout& layout)
      : inner_(std::move(inner)), layout_(layout) {}
  void set_gains(std::size_t lane, std::span<const double> gains) override {
    const std::vector<double> full = layout_.expand(gains);
    inner_->set_gains(lane, full);
  }
  void update(double t, const LaneState& s, const Reference& ref, const LaneMask& active,
              LaneValues& u) override {
    inner_->update(t, s, ref, active, u);
  }

 private:
  std::unique_ptr<ControllerLanes> inner_;
  const GainLayout& layout_;
};

class FreeGainsFactory final : public ControllerFactory {
 public:
  FreeGainsFactory(std::shared_ptr<const ControllerFactory> inner, const GainLayout& layout)
      : inner_(std::move(inner)), layout_(layout) {}

  ParameterList parameters() const override {
    ParameterList free;
    for (std::size_t i : layout_.free_indices()) free.push_back(layout_.all()[i]);
    return free;
  }

  std::unique_ptr<Controller> create(std::span<const double> gains,
                                     const ControllerSetup& setup) const override {
    if (layout_.free_indices().size() == layout_.all().size() && !layout_.space().any_log())
      return inner_->create(gains, setup);
    // One small allocation per episode, not per step.
    const std::vector<double> full = layout_.expand(gains);
    return inner_->create(full, setup);
  }

  std::unique_ptr<ControllerLanes> create_lanes(const ControllerSetup& setup) const override {
    std::unique_ptr<ControllerLanes> inner = inner_->create_lanes(setup);
    if (!inner) return nullptr;
    return std::make_unique<FreeGainsLanes>(std::move(inner), layout_);
  }

 private:
  std::shared_ptr<const ControllerFactory> inner_;
  GainLayout layout_;
};

}  // namespace

std::shared_ptr<const ControllerFactory> restrict_to_free(
    std::shared_ptr<const ControllerFactory> inner, const GainLayout& layout) {
  return std::make_shared<FreeGainsFactory>(std::move(inner), layout);
}

}  // namespace tuner::app
