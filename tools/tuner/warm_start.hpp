#pragma once
// The run's starting candidates (OptimizerSetup::initial): the controller's default gains unless
// --no-warm-start, then every --initial row, then the best gains of an --initial-from report.
#include <optional>
#include <string>
#include <vector>

#include "gain_layout.hpp"
#include "request.hpp"

namespace tuner::app {

// One starting candidate: values of the free gains in natural units, in parameters() order.
struct StartRow {
  std::vector<double> values;
  std::string where;  // "defaults", "--initial 1,2,3", "--initial-from r.json"
};

// The rows the user asked for, resolved and checked against the box (throws UsageError naming
// the value and its source). An --initial item is either every free gain's value in order
// ("1.5,0.3,...") or NAME=VALUE pairs ("phi=0.5,k_x=2"), the gains not named keeping their
// defaults (fixed gains are no part of a row). `controller` names the run's controller, which an
// --initial-from report must have tuned.
std::vector<StartRow> user_start_rows(const std::vector<Given>& initial,
                                      const std::optional<Given>& initial_from,
                                      const GainLayout& layout, const std::string& controller);

// The controller's defaults of the free gains, or nullopt (with the reason in `skipped`) when
// one lies outside the box the run searches.
std::optional<StartRow> default_start_row(const GainLayout& layout, std::string& skipped);

// "v1,v2,...": a row at full precision, as a config file's "initial" item holds it.
std::string row_text(const std::vector<double>& values);

// The rows in search coordinates, each pinned in `layout` (GainLayout::pin) so that it is
// simulated at exactly its natural values; throws UsageError when there are more than
// `population`.
Batch start_batch(const std::vector<StartRow>& rows, GainLayout& layout, std::size_t population);

}  // namespace tuner::app
