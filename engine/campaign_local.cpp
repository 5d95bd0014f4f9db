// The campaign's runs in this process, one after the other, and the choice of hand-out.
#include "campaign_queue.hpp"

#ifdef TUNER_WITH_MPI
#include "tuner/mpi/session.hpp"
#endif

namespace tuner::app {

#ifdef TUNER_WITH_MPI
std::unique_ptr<RunHandOut> make_mpi_run_hand_out(double worker_timeout_s,
                                                  bool survive_loss);  // campaign_mpi.cpp
#endif

void RunHandOut::run(const std::vector<std::size_t>& todo, const RunRequest& request_of,
                     const RunOne& run_one, const RunEnded& ended) {
  for (std::size_t run : todo) ended(run, run_one(request_of(run)));
}

std::unique_ptr<RunHandOut> make_run_hand_out([[maybe_unused]] double worker_timeout_s,
                                              [[maybe_unused]] bool survive_loss) {
#ifdef TUNER_WITH_MPI
  if (tuner::mpi::started_by_launcher())
    return make_mpi_run_hand_out(worker_timeout_s, survive_loss);
#endif
  return std::make_unique<RunHandOut>();
}

}  // namespace tuner::app
