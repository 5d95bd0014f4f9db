#pragma once
// The run's starting candidates (OptimizerSetup::initial): the controller's default gains unless
// --no-warm-start, then every --initial row, then the best gains of an --initial-from report.
#include <optional>
#include <string>
#include <vector>

#include "gain_layout.hpp"
#include "request_values.hpp"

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

// What became of the start rows in the optimizer's first batch: an optimizer that leaves some out
// never evaluates them, which the run must say (a warning, the report's warm_start).
struct StartOutcome {
  std::vector<std::string> missing;  // the `where` of every start row the batch does not hold
  // The warning line (without "tuner: warning: "), empty when every row is in the batch.
  std::string warning(const std::string& optimizer, std::size_t rows) const;
};

// Which of `rows` (in search coordinates, `initial`, as start_batch made them) `first` holds,
// compared value for value, in any position.
StartOutcome check_first_batch(const std::vector<StartRow>& rows, const Batch& initial,
                               const Batch& first);

}  // namespace tuner::app
