#pragma once
// Rank 0's dynamic work queue and the workers' loop: the transport every MPI use of the tuner
// shares (the batch evaluator hands out slices of candidates, a campaign could hand out runs).
//
// Rank 0 hands out task indices 0..n-1 to the workers as they become free (at most `in_flight`
// per worker, so a worker never waits for its next task) and, when it evaluates too, runs one
// task itself whenever none is waiting to be sent. Results come back by task index: the caller
// stores them in their own slots, so their order of arrival never matters. A worker that
// answers nothing for `timeout_s` while it holds a task, or whose connection fails, is lost: by
// default its tasks are handed out again and the run goes on without it (each task's result
// depends only on the task, so the results are the same); with survive_loss false WorkerLost
// names its rank and host. Either way the session ends without MPI_Finalize.
//
// Messages: setup (once per run, its payload to every worker, each answers), task ([index]
// payload), result ([index] payload), failure (a worker's error text), quit, and alive (empty:
// a worker inside a long task says it is still at work, so its silence clock starts again).
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "tuner/error.hpp"
#include "tuner/mpi/framing.hpp"
#include "tuner/mpi/session.hpp"

namespace tuner::mpi {

class WorkerLost : public RunError {
 public:
  WorkerLost(int rank, const std::string& host, const std::string& what);
  int rank() const { return rank_; }
  const std::string& reason() const { return reason_; }  // what happened, without rank and host

 private:
  int rank_;
  std::string reason_;
};

// A worker the queue went on without (QueueOptions::survive_loss).
struct LostRank {
  int rank = 0;
  std::string host;
  std::string what;  // why it was taken for lost
};

struct QueueOptions {
  double timeout_s = 600.0;    // a worker holding a task and silent this long is lost
  bool root_evaluates = true;  // rank 0 runs tasks too
  std::size_t in_flight = 2;   // tasks a worker holds at most
  // A worker lost during run(): its tasks go to the ranks left (or to rank 0) and run() goes on,
  // the rank listed in lost_ranks(); false: run() throws WorkerLost. A loss during setup() always
  // throws.
  bool survive_loss = true;
  void validate() const;
};

struct QueueStats {
  std::size_t bytes_sent = 0, bytes_received = 0;  // payloads and headers, this call
  std::size_t tasks_local = 0, tasks_remote = 0;
};

class WorkQueue {
 public:
  explicit WorkQueue(Session& session, QueueOptions options);
  // Quits every worker still served (a second call does nothing).
  ~WorkQueue();

  // Sends `payload` to every worker and returns each one's reply, by rank (index 0 empty).
  // A failure message from a worker throws RunError "MPI rank R on host H: its text".
  std::vector<Bytes> setup(const Bytes& payload);

  // Runs tasks [0, count): task_payload(i) is what a worker receives, take_result(i, reader)
  // reads what it sent back, run_locally(i) runs task i on rank 0 (used when root_evaluates or
  // when there is no worker).
  QueueStats run(std::size_t count, const std::function<Bytes(std::size_t)>& task_payload,
                 const std::function<void(std::size_t, Reader&)>& take_result,
                 const std::function<void(std::size_t)>& run_locally);

  // Tells every worker to leave its loop. Called by the destructor.
  void release();
  const QueueOptions& options() const { return options_; }
  void set_timeout(double seconds) {
    options_.timeout_s = seconds;
    options_.validate();
  }
  void set_root_evaluates(bool on) { options_.root_evaluates = on || session_.size() < 2; }
  void set_survive_loss(bool on) { options_.survive_loss = on; }
  int workers() const { return session_.size() - 1; }
  // The workers lost so far, in the order they were lost; none is sent anything again.
  const std::vector<LostRank>& lost_ranks() const { return lost_; }
  // One warning per lost worker: "MPI rank R on host H was lost (why); " + `what_then`.
  std::vector<std::string> loss_warnings(const std::string& what_then) const;

 private:
  void record_loss(int rank, const std::string& what);
  bool is_lost(int rank) const;

  Session& session_;
  QueueOptions options_;
  bool released_ = false;
  std::vector<LostRank> lost_;
};

// A worker's handlers: each gets a message's payload and returns the reply's; a thrown
// exception is sent to rank 0 as a failure, and the worker goes on waiting.
struct WorkerHandlers {
  std::function<Bytes(std::span<const char>)> setup;
  std::function<Bytes(std::span<const char>)> task;
};

// The worker loop (rank > 0): serves rank 0 until it says quit. Returns normally then.
void serve(Session& session, const WorkerHandlers& handlers);

// How a rank that waits for a message (rank 0 for results, a worker for its next task) spends
// the wait, from the threads each rank of this host runs: while every thread of the host's ranks
// has a core of its own, it yields its core for up to 50 ms before it sleeps, since nobody needs
// the core and a sleep's wake-up comes up to a millisecond late, several times per batch; with
// more threads than cores, it yields for 1 ms only, so that it does not take turns from a rank
// that computes. Called when a rank's evaluation threads are known (its arena).
void set_waiting_for(const Session& session, int threads_per_rank);

// A worker inside a task (on the thread that calls MPI): tells rank 0 it is still at work, at
// most once per `every_s` seconds whatever the number of calls, so a task longer than the
// timeout is not taken for a lost worker.
class AliveSignal {
 public:
  explicit AliveSignal(Session& session, double every_s = 1.0);
  void operator()();

 private:
  Session& session_;
  double every_s_;
  double last_s_ = -1e300;  // steady-clock seconds of the last message sent
};

}  // namespace tuner::mpi
