#include "mpi_run.hpp"

#include <filesystem>
#include <optional>

#include "report_file.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#ifdef TUNER_WITH_MPI
#include "tuner/mpi/mpi_evaluator.hpp"
#include "tuner/mpi/rank_supervisor.hpp"
#endif

namespace tuner::app {

using nlohmann::json;

void check_evaluator_started(const std::string& evaluator, const std::string& where,
                             const MpiRun* mpi) {
  if (evaluator == "mpi" && !mpi)
    throw UsageError(where +
                     ": mpi where the job cannot see it before it starts (a pipe, read once; a "
                     "Python config dict): give --evaluator mpi on the command line");
}

double default_worker_timeout(std::size_t batch_steps) {
  return 60.0 + 1e-5 * static_cast<double>(batch_steps);
}

MpiRun::~MpiRun() = default;

#ifdef TUNER_WITH_MPI

namespace {

class OpenMpiRun final : public MpiRun {
 public:
  OpenMpiRun() : session_(mpi::Session::get()) {
    if (session_.rank() == 0) queue_.emplace(session_, mpi::QueueOptions{});
  }
  int rank() const override { return session_.rank(); }

  std::unique_ptr<Evaluator> make_evaluator(int threads, const MpiOptions& options) override {
    queue_->set_timeout(options.worker_timeout_s);
    queue_->set_root_evaluates(options.root_evaluates);
    queue_->set_survive_loss(options.survive_loss);
    auto evaluator = std::make_unique<mpi::MpiEvaluator>(*queue_, threads, options.worker_request);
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
            {"worker_timeout_s", queue_->options().timeout_s},
            {"on_worker_loss", queue_->options().survive_loss ? "continue" : "abort"},
            {"lost_ranks", lost_ranks_json()}};
  }

  std::vector<std::string> loss_warnings() const override {
    if (!queue_) return {};
    return queue_->loss_warnings(
        "its work was done again by the ranks left, so the result is the one an uninterrupted "
        "run gives");
  }

  int serve(const WorkerRequestReader& read_request) override {
    WorkerPlugins plugins;  // the last setup's; the problem built from them outlives no setup
    EvaluationProblem built;
    mpi::serve_evaluations(session_, [&](std::span<const char> setup,
                                         const EvaluationProblem*& problem) {
      auto [request, description] = mpi::read_description_payload(setup, "the setup from rank 0");
      plugins = read_request(request);
      built = build_evaluation_problem(*plugins.registry, description);
      problem = &built;
      return plugins.threads;
    });
    return session_.failed() ? 3 : 0;
  }

 private:
  json lost_ranks_json() const {
    json out = json::array();
    for (const mpi::LostRank& l : queue_->lost_ranks())
      out.push_back({{"rank", l.rank}, {"host", l.host}, {"what", l.what}});
    return out;
  }

  mpi::Session& session_;
  std::optional<mpi::WorkQueue> queue_;  // rank 0; quits the workers however the run ends
  const mpi::MpiEvaluator* evaluator_ = nullptr;
};

}  // namespace

int end_launched_job(int status) {
  if (mpi::Session* session = mpi::Session::current()) session->set_exit_status(status);
  return status;
}

std::unique_ptr<MpiRun> MpiRun::start() {
  if (!mpi::started_by_launcher())
    throw UsageError(
        "--evaluator mpi: not started by mpirun or srun --mpi=pmix (start it as mpirun -np N "
        "tuner ... or srun --mpi=pmix -n N tuner ..., N >= 2, or use --evaluator tbb)");
  mpi::supervise_worker_rank();
  auto run = std::make_unique<OpenMpiRun>();
  if (mpi::Session::get().size() < 2)
    throw UsageError(
        "--evaluator mpi: this job has one MPI rank (start it with mpirun -np N, N "
        ">= 2, or use --evaluator tbb)");
  return run;
}

#else

int end_launched_job(int status) { return status; }

std::unique_ptr<MpiRun> MpiRun::start() {
  throw UsageError(
      "--evaluator mpi: this tuner was built without MPI (install libopenmpi-dev and rebuild with "
      "TUNER_WITH_MPI=AUTO or ON; docs/distributed.md), use --evaluator tbb");
}

#endif

}  // namespace tuner::app
