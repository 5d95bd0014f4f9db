#include "tune_summary.hpp"

#include "input_figures.hpp"
#include "margins_report.hpp"
#include "report.hpp"
#include "run_warnings.hpp"
#include "tuner/format.hpp"
#include "verification.hpp"

namespace tuner::app {

using nlohmann::json;

namespace {

// "1990 evaluations", and when whole batches stopped the run short of --max-evaluations, the
// budget too: "1990 evaluations of a budget of 2000 (the next batch would have exceeded it)".
std::string evaluations_text(const TuningResult& result,
                             const std::optional<std::uint64_t>& max_evaluations) {
  std::string text = std::to_string(result.evaluations) + " evaluations";
  if (max_evaluations && result.stop_reason == "evaluations" &&
      result.evaluations < *max_evaluations)
    text += " of a budget of " + std::to_string(*max_evaluations) +
            " (the next batch would have exceeded it)";
  return text;
}
// The command that goes on with a kept checkpoint, its path quoted for a POSIX shell when it
// holds anything but plain characters.
std::string resume_command(const std::string& checkpoint_path) {
  const bool plain =
      !checkpoint_path.empty() &&
      checkpoint_path.find_first_not_of(
          "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._/-+=:,@") ==
          std::string::npos;
  if (plain) return "tuner --resume " + checkpoint_path;
  std::string quoted = "'";
  for (char c : checkpoint_path) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return "tuner --resume " + quoted + "'";
}
}  // namespace

int print_summary(const TunePlan& plan, const TuneOutcome& outcome, std::ostream* out_stream,
                  std::ostream* err_stream) {
  const TuneRequest& s = plan.request;
  const TuneProblem& p = plan.problem;
  const TuningResult& result = outcome.search.result;
  const BestRun& best = outcome.best;
  const std::optional<std::filesystem::path>& report = plan.report_file;
  // --quiet, or no stream given: written nowhere.
  std::ostream out(s.quiet || !out_stream ? nullptr : out_stream->rdbuf());
  std::ostream err(err_stream ? err_stream->rdbuf() : nullptr);
  out << s.optimizer_name << " on " << s.spec.controller << ": " << to_string(result.status)
      << " (stop_reason: " << result.stop_reason << ") after "
      << result.history.size() - (result.history.empty() ? 0 : 1) << " iterations, "
      << evaluations_text(result, s.max_evaluations) << ", " << result.wall_s << " s\n  best cost "
      << format_number(result.best_cost) << "  gains";
  for (std::size_t i = 0; i < best.gains.size(); ++i)
    out << ' ' << p.controller_params[i].name << '=' << format_number(best.gains[i]);
  out << '\n';
  for (std::size_t j = 0; j < p.nominal.evaluation.cases.size(); ++j) {
    const std::string& name = p.nominal.evaluation.cases[j].scenario.name;
    const json& m = best.metrics[name];
    out << "  " << name << ": " << m["status"].get<std::string>() << ", ISE "
        << m["ise"].get<double>() << ", " << best.peaks[j] << ", "
        << input_figures(best.episodes[j].metrics, p.problem.shape) << "\n";
  }
  const std::string unlimited =
      no_input_limit_line(p.nominal.evaluation.cases, best.episodes, p.problem.shape);
  if (!unlimited.empty()) out << "  " << unlimited << '\n';
  const bool constrained =
      !p.problem.evaluation.objective.constraints.empty() || !s.margin_constraints.empty();
  if (constrained && !best.feasible) {
    out << "  infeasible: nothing found meets every constraint; the best candidate "
        << (!best.broken.empty()      ? "breaks"
            : best.variations.empty() ? "meets them but falls"
                                      : "meets them on the nominal plant, not on every "
                                        "plant set (variations in the report)")
        << '\n';
    for (const std::string& b : best.broken) out << "    " << b << '\n';
  } else if (constrained) {
    out << "  feasible: every constraint holds in every scenario\n";
    for (const std::string& b : best.constraint_lines) out << "    " << b << '\n';
  }
  out << "  " << verification_line(best.verification) << '\n';
  if (!best.variations.empty()) out << "  " << variations_line(best.variations) << '\n';
  out << "  " << stability_line(best.stability) << '\n';
  if (report) out << "  report: " << report->string() << '\n';
  // Under --quiet the warnings go to stderr, except after a run in which every episode failed:
  // its one stderr line is the failure (the warnings are in the report).
  const bool warn = !s.quiet || result.status != TuningStatus::failed;
  for (const std::string& w : outcome.warnings)
    if (w != best.fall_warning && warn)
      (s.quiet ? err << "tuner: warning: " : out << "  warning: ") << w << '\n';
  out.flush();
  if (result.status == TuningStatus::failed) {
    err << "tuner: every episode failed; the first: "
        << (result.failures.empty() ? "no message" : result.failures.front()) << '\n';
    return 3;
  }
  if (!best.fall_warning.empty()) err << "tuner: warning: " << best.fall_warning << '\n';
  if (result.status == TuningStatus::interrupted) {
    if (!s.checkpoint_path.empty())
      err << "tuner: interrupted; the checkpoint is kept, go on with: "
          << resume_command(s.checkpoint_path) << '\n';
    return 130;
  }
  if (s.verify.required && !best.verified) {
    err << "tuner: --require-verified: "
        << (best.verification.skipped ? "the verification was skipped (--verify-horizon 0)"
                                      : "the best gains do not pass their verification")
        << (report ? " (report written: " + report->string() + ")" : "") << '\n';
    return 3;
  }
  return 0;
}

}  // namespace tuner::app
