// The tune run: plan, evaluator, search, report file and summary (engine.hpp: tune).
#include <iostream>
#include <optional>

#include "atomic_file.hpp"
#include "engine.hpp"
#include "mpi_run.hpp"
#include "registry_setup.hpp"
#include "report.hpp"
#include "run_warnings.hpp"
#include "tune_plan.hpp"
#include "tune_search.hpp"
#include "tune_summary.hpp"
#include "tuner/error.hpp"

namespace tuner::app {

namespace {

using nlohmann::json;

// tune()'s hooks as the run's observer.
class HooksObserver final : public TuneObserver {
 public:
  explicit HooksObserver(const TuneHooks& hooks) : hooks_(hooks) {}
  std::unique_ptr<TuneProgress> progress(const ProgressPlan& plan) override {
    return hooks_.progress ? hooks_.progress(plan) : nullptr;
  }
  void batch_evaluated() override {
    if (hooks_.on_batch) hooks_.on_batch();
  }
  void iteration_ended(const json& entry) override {
    if (hooks_.on_iteration) hooks_.on_iteration(entry);
  }
  void warning(const std::string& line) override {
    if (hooks_.err) *hooks_.err << "tuner: warning: " << line << std::endl;
  }
  const std::atomic<bool>* stop() const override { return hooks_.stop; }

 private:
  const TuneHooks& hooks_;
};

}  // namespace

// The tune run: plan, evaluator, search, report file and summary (engine.hpp: tune).
int tune(const RequestValues& given, const TuneHooks& hooks) {
  PlanHooks plan_hooks;
  plan_hooks.every_problem = hooks.every_problem;
  plan_hooks.report_in_memory = hooks.report != nullptr;
  plan_hooks.configure = hooks.configure;
  plan_hooks.mpi = hooks.mpi;
  TunePlan planned = plan(given, plan_hooks);
  // Checked now, so an unwritable report fails before any work; its temporary file is made only
  // when it is written, so a run killed before leaves none.
  if (planned.report_file) AtomicFile::check_writable(*planned.report_file, "report");
  // Only now: a run refused above prints its one error line and no warnings.
  print_registry_warnings(*planned.registry, hooks.err);

  const std::unique_ptr<Evaluator> evaluator = make_evaluator(planned, hooks.err);
  HooksObserver observer(hooks);
  TuneOutcome outcome = run(planned, *evaluator, observer);
  if (planned.report_file) {
    AtomicFile file(*planned.report_file, "report");
    write_json(file.stream(), outcome.report);
    file.commit();
  }
  if (hooks.report) {
    *hooks.report = std::move(outcome.report);
    return outcome.search.result.status == TuningStatus::interrupted ? 130 : 0;
  }
  return print_summary(planned, outcome, hooks.out, hooks.err);
}

}  // namespace tuner::app
