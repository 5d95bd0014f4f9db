// The campaign's runs over MPI ranks, on libtuner-mpi's work queue: rank 0 hands out whole runs
// (one at a time to each worker, so no run waits behind another while a rank is free) and
// writes the index; the workers run them, each with its own oneTBB pool of --threads, and write
// their reports and checkpoints themselves in the shared output folder (docs/campaigns.md).
// With more than one rank, rank 0 runs no run itself: it would stop handing out runs for as long
// as its own run took.
#ifdef TUNER_WITH_MPI  // built without MPI, a campaign runs in one process (campaign_local.cpp)
#include <algorithm>
#include <optional>
#include <span>
#include <string>

#include "campaign_queue.hpp"
#include "tuner/mpi/rank_supervisor.hpp"
#include "tuner/mpi/work_queue.hpp"

namespace tuner::app {

namespace {

using nlohmann::json;

mpi::Bytes text_bytes(const std::string& text) {
  mpi::Writer w;
  w.str(text);
  return w.take();
}

std::string bytes_text(std::span<const char> bytes, int from) {
  mpi::Reader r(bytes, from);
  std::string text = r.str();
  r.expect_end();
  return text;
}

// A run may take hours, so a worker's silence is counted from its last batch, not from the run's
// start: it says it is at work after every batch (RunHandOut::at_work). Each worker rank runs
// under a supervisor (mpi/rank_supervisor.hpp), so a killed worker is found by its silence and
// the campaign ends with rank 0's line and status, as a tuning run over ranks does.
class MpiRunHandOut : public RunHandOut {
 public:
  MpiRunHandOut(double worker_timeout_s, bool survive_loss)
      : session_((mpi::supervise_worker_rank(), mpi::Session::get())),
        alive_(session_, std::min(1.0, worker_timeout_s / 4)) {
    if (session_.rank() != 0) return;
    mpi::QueueOptions options;
    options.timeout_s = worker_timeout_s;
    options.in_flight = 1;
    options.root_evaluates = session_.size() < 2;
    options.survive_loss = survive_loss;
    queue_.emplace(session_, options);  // its destructor releases the workers, whatever happens
  }

  bool root() const override { return session_.rank() == 0; }
  void at_work() override { alive_(); }

  void serve(const PlanRuns& plan, const RunOne& run_one) override {
    mpi::WorkerHandlers handlers;
    handlers.setup = [&](std::span<const char> payload) {
      plan(json::parse(bytes_text(payload, 0)));
      return mpi::Bytes{};
    };
    handlers.task = [&](std::span<const char> payload) {
      return text_bytes(run_one(json::parse(bytes_text(payload, 0))).dump());
    };
    mpi::serve(session_, handlers);
  }

  void check_workers(const json& requests) override {
    (void)queue_->setup(text_bytes(requests.dump()));  // a worker's failure: RunError
  }

  void run(const std::vector<std::size_t>& todo, const RunRequest& request_of,
           const RunOne& run_one, const RunEnded& ended) override {
    queue_->run(
        todo.size(), [&](std::size_t k) { return text_bytes(request_of(todo[k]).dump()); },
        [&](std::size_t k, mpi::Reader& r) { ended(todo[k], json::parse(r.str())); },
        [&](std::size_t k) { ended(todo[k], run_one(request_of(todo[k]))); });
    queue_->release();
  }

  std::vector<std::string> loss_warnings() const override {
    return queue_->loss_warnings("the run it held was run again by another rank");
  }

 private:
  mpi::Session& session_;
  mpi::AliveSignal alive_;
  std::optional<mpi::WorkQueue> queue_;
};

}  // namespace

std::unique_ptr<RunHandOut> make_mpi_run_hand_out(double worker_timeout_s, bool survive_loss) {
  return std::make_unique<MpiRunHandOut>(worker_timeout_s, survive_loss);
}

}  // namespace tuner::app

#endif  // TUNER_WITH_MPI
