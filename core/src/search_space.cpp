#include "tuner/search_space.hpp"

#include <algorithm>
#include <cmath>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner {

SearchSpace::SearchSpace(const Box& natural, std::vector<ParameterScale> scales,
                         std::span<const std::string> names, const std::string& where)
    : natural_(natural), search_(natural), scales_(std::move(scales)) {
  for (std::size_t j = 0; j < scales_.size(); ++j) {
    if (!is_log(j)) continue;
    if (!(natural_.lower[j] > 0.0))
      throw UsageError(where + ": " + names[j] + " is searched on a log scale, so its box [" +
                       format_number(natural_.lower[j]) + ", " + format_number(natural_.upper[j]) +
                       "] must be positive (lower > 0)");
    search_.lower[j] = std::log10(natural_.lower[j]);
    search_.upper[j] = std::log10(natural_.upper[j]);
  }
}

bool SearchSpace::any_log() const {
  return std::ranges::any_of(scales_, [](ParameterScale s) { return s == ParameterScale::log; });
}

double SearchSpace::to_search(std::size_t j, double natural) const {
  return is_log(j) ? std::log10(natural) : natural;
}

double SearchSpace::to_natural(std::size_t j, double search) const {
  if (!is_log(j)) return search;
  if (search <= search_.lower[j]) return natural_.lower[j];
  if (search >= search_.upper[j]) return natural_.upper[j];
  return std::pow(10.0, search);
}

void SearchSpace::to_natural(std::span<const double> search, std::span<double> out) const {
  for (std::size_t j = 0; j < scales_.size(); ++j) out[j] = to_natural(j, search[j]);
}

void SearchSpace::to_search(std::span<const double> natural, std::span<double> out) const {
  for (std::size_t j = 0; j < scales_.size(); ++j) out[j] = to_search(j, natural[j]);
}

}  // namespace tuner
