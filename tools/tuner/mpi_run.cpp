#include "mpi_run.hpp"

#include <algorithm>

#include "tuner/error.hpp"
#include "tuner/format.hpp"
#ifdef TUNER_WITH_MPI
#include "tuner/mpi/mpi_evaluator.hpp"
#endif

namespace tuner::app {

using nlohmann::json;

bool wants_mpi(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--evaluator=mpi") return true;
    if (args[i] == "--evaluator" && i + 1 < args.size() && args[i + 1] == "mpi") return true;
  }
  return false;
}

double default_worker_timeout(std::size_t batch_steps) {
  return 60.0 + 1e-5 * static_cast<double>(batch_steps);
}

MpiRun::~MpiRun() = default;

namespace {
std::string plugin_text(const json& p) {
  return p.value("kind", "?") + " '" + p.value("name", "?") + "' " + p.value("version", "?") +
         " (API " + std::to_string(p.value("api_version", 0)) + ")";
}
}  // namespace

std::string run_difference(const json& rank0, const json& here) {
  const json none = json::array();
  const json& theirs = rank0.contains("plugins") ? rank0["plugins"] : none;
  const json& mine = here.contains("plugins") ? here["plugins"] : none;
  for (const json& p : theirs) {
    const auto same_plugin = [&](const json& q) {
      return q.value("kind", "") == p.value("kind", "") &&
             q.value("name", "") == p.value("name", "");
    };
    const auto it = std::find_if(mine.begin(), mine.end(), same_plugin);
    if (it == mine.end()) return "plugin " + plugin_text(p) + " of rank 0 is not loaded here";
    if (*it != p)
      return "plugin " + plugin_text(*it) + " is loaded here, rank 0 has " + plugin_text(p);
  }
  if (rank0 == here) return "";
  for (const auto& [key, value] : rank0.items())
    if (!here.contains(key) || here[key] != value)
      return "its run differs from rank 0's in \"" + key +
             "\" (the same command line and files "
             "on every rank)";
  return "its run differs from rank 0's";
}

#ifdef TUNER_WITH_MPI

namespace {

class OpenMpiRun final : public MpiRun {
 public:
  OpenMpiRun() : session_(mpi::Session::get()) {
    if (session_.rank() == 0) queue_.emplace(session_, mpi::QueueOptions{});
  }
  int rank() const override { return session_.rank(); }

  std::unique_ptr<Evaluator> make_evaluator(int threads, const MpiOptions& options,
                                            const json& setup) override {
    queue_->set_timeout(options.worker_timeout_s);
    queue_->set_root_evaluates(options.root_evaluates);
    const std::string text = setup.dump();
    auto evaluator =
        std::make_unique<mpi::MpiEvaluator>(*queue_, threads, mpi::Bytes(text.begin(), text.end()));
    evaluator_ = evaluator.get();
    return evaluator;
  }

  json report_json() const override {
    if (!evaluator_) return nullptr;
    const mpi::MpiEvaluatorInfo& info = evaluator_->info();
    return {{"backend", "mpi"},
            {"ranks", info.ranks},
            {"hosts", session_.distinct_hosts()},
            {"rank_hosts", info.hosts},
            {"threads_per_rank", info.threads_per_rank},
            {"root_evaluates", info.root_evaluates},
            {"worker_timeout_s", queue_->options().timeout_s}};
  }

  void serve(const EvaluationProblem* problem, int threads, const std::string& error,
             const json& run) override {
    mpi::serve_evaluations(session_, problem, threads, [&](std::span<const char> payload) {
      if (!error.empty()) return error;
      return run_difference(json::parse(payload.begin(), payload.end()), run);
    });
  }

 private:
  mpi::Session& session_;
  std::optional<mpi::WorkQueue> queue_;  // rank 0; quits the workers however the run ends
  const mpi::MpiEvaluator* evaluator_ = nullptr;
};

}  // namespace

std::unique_ptr<MpiRun> MpiRun::start() {
  if (!mpi::started_by_launcher())
    throw UsageError(
        "--evaluator mpi: not started by mpirun or srun (start it as mpirun -np N tuner ..., N "
        ">= 2, or use --evaluator tbb)");
  auto run = std::make_unique<OpenMpiRun>();
  if (mpi::Session::get().size() < 2)
    throw UsageError(
        "--evaluator mpi: this job has one MPI rank (start it with mpirun -np N, N "
        ">= 2, or use --evaluator tbb)");
  return run;
}

#else

std::unique_ptr<MpiRun> MpiRun::start() {
  throw UsageError(
      "--evaluator mpi: this tuner was built without MPI (install libopenmpi-dev and rebuild with "
      "TUNER_WITH_MPI=AUTO or ON; docs/distributed.md), use --evaluator tbb");
}

#endif

}  // namespace tuner::app
