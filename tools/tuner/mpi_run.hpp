#pragma once
// `--evaluator mpi` in the tuner command: the MPI session, rank 0's work queue and the evaluator
// it drives, and the workers' side. Without an MPI build every entry point is a one-line usage
// error, so the rest of the command knows nothing of MPI.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "tuner/evaluator.hpp"

namespace tuner::app {

// True when args ask for the MPI evaluator (--evaluator mpi or --evaluator=mpi). Decided from
// the command line alone, before anything is read, so that only rank 0 reports bad input.
bool wants_mpi(const std::vector<std::string>& args);

struct MpiOptions {
  double worker_timeout_s = 0.0;  // 0: the default for the run (default_worker_timeout)
  bool root_evaluates = true;
};

// 60 s plus 10 us per integration step of a whole batch of episodes that run their full
// duration: some 200 times what a step costs on one core today, so a long episode never trips
// it, while a dead worker is found within minutes.
double default_worker_timeout(std::size_t batch_steps);

// The MPI side of one tuner process. Starting it initializes MPI; the checks (built with MPI,
// started by a launcher, at least two ranks) are UsageErrors.
class MpiRun {
 public:
  static std::unique_ptr<MpiRun> start();
  virtual ~MpiRun();
  virtual int rank() const = 0;
  // Rank 0: the evaluator over the workers. `setup` is what every worker checks its own run
  // against (the run identity a checkpoint records).
  virtual std::unique_ptr<Evaluator> make_evaluator(int threads, const MpiOptions& options,
                                                    const nlohmann::json& setup) = 0;
  // The report's "evaluator" object for the evaluator made here.
  virtual nlohmann::json report_json() const = 0;
  // Rank > 0: serves rank 0 until it says quit. `problem` null: `error` says why this rank has
  // none (sent back at setup). `run` is this rank's run identity, compared with rank 0's.
  virtual void serve(const EvaluationProblem* problem, int threads, const std::string& error,
                     const nlohmann::json& run) = 0;
};

// What differs between rank 0's run identity and this rank's, naming a plugin first; empty
// when they are the same.
std::string run_difference(const nlohmann::json& rank0, const nlohmann::json& here);

}  // namespace tuner::app
