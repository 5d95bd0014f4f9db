#pragma once
// The one transform between a tuned parameter's natural units and the coordinates an optimizer
// searches: a log-scale parameter (ParameterSpec::scale) is searched as log10 of its value, a
// linear one as itself. Every optimizer gets the box, its warm-start rows and its candidates in
// search coordinates; the engine maps each candidate back before its episodes and reports
// natural units.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "tuner/export.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/parameter.hpp"

namespace tuner {

class TUNER_CORE_EXPORT SearchSpace {
 public:
  SearchSpace() = default;
  // `natural` is the box in natural units, one scale per dimension. Throws UsageError naming
  // `where` and the parameter when a log dimension's lower bound is not > 0.
  SearchSpace(const Box& natural, std::vector<ParameterScale> scales,
              std::span<const std::string> names, const std::string& where);

  std::size_t dim() const { return scales_.size(); }
  bool is_log(std::size_t j) const { return scales_[j] == ParameterScale::log; }
  bool any_log() const;
  const Box& natural_box() const { return natural_; }
  const Box& search_box() const { return search_; }

  // One component. to_natural lands inside the natural box for a value inside the search box
  // (10^log10(b) may miss b by a rounding step, so the ends are pinned).
  double to_search(std::size_t j, double natural) const;
  double to_natural(std::size_t j, double search) const;
  // A whole row; `out` has dim() elements. Allocates nothing.
  void to_natural(std::span<const double> search, std::span<double> out) const;
  void to_search(std::span<const double> natural, std::span<double> out) const;

 private:
  Box natural_, search_;
  std::vector<ParameterScale> scales_;
};

}  // namespace tuner
