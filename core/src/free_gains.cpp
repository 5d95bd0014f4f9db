#include "tuner/free_gains.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tuner/error.hpp"

namespace tuner {

FreeGainMap::FreeGainMap(FreeGainLayout layout, const std::string& where)
    : layout_(std::move(layout)) {
  const std::size_t n = layout_.parameters.size();
  const std::size_t free = layout_.free.size();
  if (layout_.values.size() != n)
    throw UsageError(where + ": " + std::to_string(layout_.values.size()) + " values for " +
                     std::to_string(n) + " controller parameters");
  if (free == 0) throw UsageError(where + ": no controller parameter is free; nothing to tune");
  for (std::size_t j = 0; j < free; ++j)
    if (layout_.free[j] >= n || (j > 0 && layout_.free[j] <= layout_.free[j - 1]))
      throw UsageError(where + ": the free indices must be ascending and below " +
                       std::to_string(n));
  if (layout_.box.lower.size() != free || layout_.box.upper.size() != free)
    throw UsageError(where + ": the box has " + std::to_string(layout_.box.lower.size()) + " and " +
                     std::to_string(layout_.box.upper.size()) + " bounds for " +
                     std::to_string(free) + " free parameters");
  std::vector<ParameterScale> scales;
  std::vector<std::string> names;
  for (std::size_t i : layout_.free) {
    scales.push_back(layout_.parameters[i].scale);
    names.push_back(layout_.parameters[i].name);
  }
  space_ = SearchSpace(layout_.box, std::move(scales), names, where);
  for (const PinnedRow& row : layout_.pinned)
    if (row.search.size() != free || row.natural.size() != free)
      throw UsageError(where + ": a pinned row does not have one value per free parameter");
}

bool FreeGainMap::is_identity() const {
  return layout_.free.size() == layout_.parameters.size() && !space_.any_log();
}

std::vector<double> FreeGainMap::expand(std::span<const double> free_values) const {
  const std::vector<std::size_t>& free = layout_.free;
  // A row of another dimension would be read past its end (a caller's batch of the wrong width).
  if (free_values.size() != free.size())
    throw std::invalid_argument("free gains: " + std::to_string(free_values.size()) +
                                " values for " + std::to_string(free.size()) + " free parameters");
  std::vector<double> full = layout_.values;
  for (const PinnedRow& row : layout_.pinned)
    if (std::ranges::equal(row.search, free_values)) {
      for (std::size_t j = 0; j < free.size(); ++j) full[free[j]] = row.natural[j];
      return full;
    }
  for (std::size_t j = 0; j < free.size(); ++j)
    full[free[j]] = space_.to_natural(j, free_values[j]);
  return full;
}

std::vector<double> FreeGainMap::pin(std::span<const double> natural_free_values) {
  std::vector<double> search(layout_.free.size());
  space_.to_search(natural_free_values, search);
  // Linear dimensions map back exactly: only a log-scale search needs the row remembered, and
  // once (expand() takes the first row that matches).
  const auto same = [&](const PinnedRow& row) { return row.search == search; };
  if (space_.any_log() && std::ranges::none_of(layout_.pinned, same))
    layout_.pinned.push_back(
        {search, std::vector<double>(natural_free_values.begin(), natural_free_values.end())});
  return search;
}

namespace {

// The lanes of the inner controller, each lane's free gains expanded to every gain.
class FreeGainsLanes final : public ControllerLanes {
 public:
  FreeGainsLanes(std::unique_ptr<ControllerLanes> inner, const FreeGainMap& map)
      : inner_(std::move(inner)), map_(map) {}
  void set_gains(std::size_t lane, std::span<const double> gains) override {
    if (map_.is_identity()) return inner_->set_gains(lane, gains);
    const std::vector<double> full = map_.expand(gains);
    inner_->set_gains(lane, full);
  }
  void update(const LaneValues& t, const LaneState& s, const LaneReference& ref,
              const LaneMask& active, LaneValues& u) override {
    inner_->update(t, s, ref, active, u);
  }

 private:
  std::unique_ptr<ControllerLanes> inner_;
  const FreeGainMap& map_;  // the factory's, which outlives every controller it makes
};

class FreeGainsFactory final : public ControllerFactory {
 public:
  FreeGainsFactory(std::shared_ptr<const ControllerFactory> inner, FreeGainMap map)
      : inner_(std::move(inner)), map_(std::move(map)) {}

  ParameterList parameters() const override {
    ParameterList free;
    for (std::size_t i : map_.layout().free) free.push_back(map_.layout().parameters[i]);
    return free;
  }

  std::unique_ptr<Controller> create(std::span<const double> gains,
                                     const ControllerSetup& setup) const override {
    if (map_.is_identity()) return inner_->create(gains, setup);
    // One small allocation per episode, not per step.
    const std::vector<double> full = map_.expand(gains);
    return inner_->create(full, setup);
  }

  std::optional<ControllerLinearization> linearization(
      std::span<const double> gains, const ControllerSetup& setup) const override {
    if (map_.is_identity()) return inner_->linearization(gains, setup);
    const std::vector<double> full = map_.expand(gains);
    return inner_->linearization(full, setup);
  }

  std::unique_ptr<ControllerLanes> create_lanes(const ControllerSetup& setup) const override {
    std::unique_ptr<ControllerLanes> inner = inner_->create_lanes(setup);
    if (!inner) return nullptr;
    return std::make_unique<FreeGainsLanes>(std::move(inner), map_);
  }

 private:
  std::shared_ptr<const ControllerFactory> inner_;
  FreeGainMap map_;
};

}  // namespace

std::shared_ptr<const ControllerFactory> restrict_to_free(
    std::shared_ptr<const ControllerFactory> inner, FreeGainMap map) {
  return std::make_shared<FreeGainsFactory>(std::move(inner), std::move(map));
}

}  // namespace tuner
