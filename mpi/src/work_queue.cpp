#include "tuner/mpi/work_queue.hpp"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <list>
#include <thread>

#include "tuner/format.hpp"
#include "tuner/mpi/rank_supervisor.hpp"

namespace tuner::mpi {

namespace {

enum Tag : int { kSetup = 11, kTask = 12, kResult = 13, kFailure = 14, kQuit = 15, kAlive = 16 };
// A quit's one byte: how the worker leaves.
enum QuitKind : char { kQuitNormal = 0, kQuitFailed = 1, kQuitLost = 2 };

using Clock = std::chrono::steady_clock;

// How long a waiting rank only yields its core before it sleeps (set_waiting_for).
std::atomic<std::int64_t> g_yield_us{1000};

// Between probes that found nothing. For the first part of waiting a rank only yields its core
// (an answer usually comes within it; set_waiting_for says how long); after that it sleeps, 50
// us at first and twice as long each time up to 1 ms: a rank waiting long (a worker while rank 0
// ends its slices) would otherwise wake 20,000 times a second, and on a host with more threads
// than cores each wake-up preempts a rank that computes.
class Idle {
 public:
  void operator()() {
    if (Clock::now() - since_ < std::chrono::microseconds(g_yield_us.load())) {
      std::this_thread::yield();
      return;
    }
    std::this_thread::sleep_for(sleep_);
    sleep_ = std::min(2 * sleep_, std::chrono::microseconds(1000));
  }
  void reset() {
    since_ = Clock::now();
    sleep_ = std::chrono::microseconds(50);
  }

 private:
  Clock::time_point since_ = Clock::now();
  std::chrono::microseconds sleep_{50};
};

struct Incoming {
  int source = 0;
  int tag = 0;
  Bytes payload;
};

// A message from `source` (MPI_ANY_SOURCE: any), if one has arrived. Throws on an MPI error.
bool poll(int source, Incoming& in) {
  int flag = 0;
  MPI_Status status;
  MPI_Message message;
  if (MPI_Improbe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &message, &status) != MPI_SUCCESS)
    throw RunError("MPI_Improbe failed");
  if (!flag) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  in.source = status.MPI_SOURCE;
  in.tag = status.MPI_TAG;
  in.payload.resize(static_cast<std::size_t>(count));
  if (MPI_Mrecv(in.payload.data(), count, MPI_BYTE, &message, MPI_STATUS_IGNORE) != MPI_SUCCESS)
    throw RunError("MPI_Mrecv from rank " + std::to_string(in.source) + " failed");
  return true;
}

// Rank 0's sends are non-blocking: a dead peer must not stall it, and a send's buffer lives
// until the send completes.
class Outbox {
 public:
  // survive: a lost rank leaves the session without MPI_Finalize but not failed (the run goes
  // on without it, WorkQueue::run); otherwise the session fails with it.
  explicit Outbox(Session& session, bool survive = false) : session_(session), survive_(survive) {}
  void send(int dest, int tag, Bytes bytes) {
    pending_.push_back({dest, std::move(bytes), MPI_REQUEST_NULL});
    Pending& p = pending_.back();
    if (MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, dest, tag,
                  MPI_COMM_WORLD, &p.request) != MPI_SUCCESS)
      lost(dest, "sending to it failed");
    sent_ += p.bytes.size();
  }
  // Completes what can be completed; a failed send loses its rank.
  void progress() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      if (MPI_Test(&it->request, &done, MPI_STATUS_IGNORE) != MPI_SUCCESS)
        lost(it->dest, "its connection failed");
      it = done ? pending_.erase(it) : std::next(it);
    }
  }
  // Waits for every send, at most `timeout_s`; sends still pending then are cancelled.
  void drain(double timeout_s) {
    const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
    Idle idle;
    while (!pending_.empty() && Clock::now() < until) {
      try {
        progress();
      } catch (const WorkerLost&) {
        return;
      }
      if (!pending_.empty()) idle();
    }
  }
  std::size_t sent() const { return sent_; }
  [[noreturn]] void lost(int rank, const std::string& what) {
    if (survive_)
      session_.leave_without_finalize();
    else
      session_.abandon();
    throw WorkerLost(rank, session_.host_of(rank), what);
  }
  // Sends to a lost rank are never tested again. MPI may still hold their requests and read
  // their buffers, so those live until the process ends (a handful of small messages per lost
  // rank, never freed on purpose).
  void forget(int rank) {
    static auto* const kept = new std::list<Pending>;
    for (auto it = pending_.begin(); it != pending_.end();)
      if (it->dest == rank)
        kept->splice(kept->end(), pending_, it++);
      else
        ++it;
  }

 private:
  struct Pending {
    int dest;
    Bytes bytes;
    MPI_Request request;
  };
  Session& session_;
  bool survive_;
  std::list<Pending> pending_;
  std::size_t sent_ = 0;
};

// Rank 0's side of the heartbeat: an alive message to every worker at most every `every_s`, from
// wherever rank 0 waits on the queue (setup, run, drain), so that a worker can tell a rank 0 that
// is busy from one that is gone.
class Heartbeat {
 public:
  Heartbeat(Session& session, double timeout_s)
      : session_(session), every_(std::min(1.0, timeout_s / 4)) {}
  // `skip`: the ranks lost so far.
  void operator()(Outbox& out, const std::function<bool(int)>& skip = {}) {
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_).count() < every_) return;
    last_ = now;
    for (int r = 1; r < session_.size(); ++r)
      if (!skip || !skip(r)) out.send(r, kAlive, {});
  }

 private:
  Session& session_;
  double every_;
  Clock::time_point last_ = Clock::now();
};

// A worker's side: when it last heard from rank 0, and how long a silence means rank 0 is gone
// (rank 0's worker timeout, from the setup; before it, the default). Rank 0 killed leaves the
// worker's next receive or send waiting for ever, and the job with it under a launch that does
// not end a job on one rank's death: the worker then ends itself, one line and exit 3.
struct RootWatch {
  Clock::time_point heard = Clock::now();
  double limit_s = QueueOptions{}.timeout_s;

  void heard_now() { heard = Clock::now(); }
  // Reads rank 0's alive messages, if any have arrived, without touching its other messages.
  void take_alive() {
    int flag = 1;
    while (flag) {
      MPI_Message message;
      MPI_Status status;
      if (MPI_Improbe(0, kAlive, MPI_COMM_WORLD, &flag, &message, &status) != MPI_SUCCESS) return;
      if (!flag) return;
      char none = 0;
      MPI_Mrecv(&none, 0, MPI_BYTE, &message, MPI_STATUS_IGNORE);
      heard_now();
    }
  }
  void give_up_if_silent(Session& session) const {
    if (std::chrono::duration<double>(Clock::now() - heard).count() <= limit_s) return;
    const std::string line = "tuner: MPI rank " + std::to_string(session.rank()) + " on host " +
                             session.host() + ": no word from rank 0 (on host " +
                             session.host_of(0) + ") within " + format_number(limit_s) +
                             " s (the worker timeout); rank 0 is lost, this rank ends\n";
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
    wake_supervisor();  // _Exit runs no exit handler
    std::_Exit(3);      // no MPI_Finalize (it would wait for rank 0), no destructor that calls MPI
  }
};

RootWatch& root_watch() {
  static RootWatch watch;
  return watch;
}

// A worker's reply: sent without blocking, so that a rank 0 that is gone (a large reply waits
// for its receive) ends this rank after the silence limit instead of holding it for ever.
void send_to_root(Session& session, const Bytes& reply, int tag) {
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Isend(reply.data(), static_cast<int>(reply.size()), MPI_BYTE, 0, tag, MPI_COMM_WORLD,
            &request);
  RootWatch& watch = root_watch();
  Idle idle;
  for (;;) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    watch.take_alive();
    watch.give_up_if_silent(session);
    idle();
  }
}

Bytes framed(std::uint64_t index, const Bytes& payload) {
  Writer w;
  w.u64(index);
  w.raw(payload.data(), payload.size());
  return w.take();
}

std::string failure_text(const Incoming& in) {
  return std::string(in.payload.begin(), in.payload.end());
}

}  // namespace

WorkerLost::WorkerLost(int rank, const std::string& host, const std::string& what)
    : RunError("MPI rank " + std::to_string(rank) + " on host " + host + ": " + what),
      rank_(rank),
      reason_(what) {}

void QueueOptions::validate() const {
  if (!(timeout_s > 0.0) || !std::isfinite(timeout_s))
    throw UsageError("the worker timeout must be positive seconds, not " +
                     format_number(timeout_s));
  if (in_flight == 0) throw UsageError("a worker must hold at least one task");
}

WorkQueue::WorkQueue(Session& session, QueueOptions options)
    : session_(session), options_(options) {
  options_.validate();
  if (session_.rank() != 0) throw std::logic_error("the work queue runs on rank 0");
  if (!options_.root_evaluates && session_.size() < 2)
    throw UsageError("--mpi-root-evaluates false: there is no other MPI rank to evaluate (" +
                     std::to_string(session_.size()) + " rank)");
}

WorkQueue::~WorkQueue() {
  try {
    release();
  } catch (...) {
  }
}

void WorkQueue::release() {
  if (released_) return;
  released_ = true;
  Outbox out(session_, options_.survive_loss);
  try {
    // After a loss, the workers leave without MPI_Finalize too: it would wait for the lost rank
    // (kQuitFailed: and with the run's failure; kQuitLost: the run went on without it).
    const Bytes quit(1, session_.failed()                  ? kQuitFailed
                        : session_.left_without_finalize() ? kQuitLost
                                                           : kQuitNormal);
    for (int r = 1; r < session_.size(); ++r)
      if (!is_lost(r)) out.send(r, kQuit, quit);
  } catch (const WorkerLost&) {
  }
  out.drain(session_.abandoned() ? 1.0 : options_.timeout_s);
}

std::vector<Bytes> WorkQueue::setup(const Bytes& payload) {
  Outbox out(session_);
  Heartbeat heartbeat(session_, options_.timeout_s);
  // The worker timeout first: how long a worker waits for rank 0 before it takes it for lost.
  Writer framed_setup;
  framed_setup.f64(options_.timeout_s);
  framed_setup.raw(payload.data(), payload.size());
  const Bytes setup_bytes = framed_setup.take();
  for (int r = 1; r < session_.size(); ++r) out.send(r, kSetup, setup_bytes);
  std::vector<Bytes> replies(static_cast<std::size_t>(session_.size()));
  std::vector<bool> answered(replies.size(), false);
  int waiting = session_.size() - 1;
  const auto start = Clock::now();
  Incoming in;
  Idle idle;
  while (waiting > 0) {
    out.progress();
    heartbeat(out);
    if (poll(MPI_ANY_SOURCE, in)) {
      const auto r = static_cast<std::size_t>(in.source);
      if (in.tag == kFailure)
        throw RunError("MPI rank " + std::to_string(in.source) + " on host " +
                       session_.host_of(in.source) + ": " + failure_text(in));
      if (in.tag != kSetup || answered[r])
        throw RunError("MPI rank " + std::to_string(in.source) +
                       " answered the setup out of turn (tag " + std::to_string(in.tag) + ")");
      replies[r] = std::move(in.payload);
      answered[r] = true;
      --waiting;
      continue;
    }
    if (std::chrono::duration<double>(Clock::now() - start).count() > options_.timeout_s)
      for (int r = 1; r < session_.size(); ++r)
        if (!answered[static_cast<std::size_t>(r)])
          out.lost(r, "no answer to the setup within " + format_number(options_.timeout_s) +
                          " s (--worker-timeout)");
    idle();
  }
  out.drain(options_.timeout_s);
  return replies;
}

void WorkQueue::record_loss(int rank, const std::string& what) {
  session_.leave_without_finalize();  // a lost rank cannot take part in MPI_Finalize
  lost_.push_back({rank, session_.host_of(rank), what});
}

std::vector<std::string> WorkQueue::loss_warnings(const std::string& what_then) const {
  std::vector<std::string> out;
  for (const LostRank& l : lost_)
    out.push_back("MPI rank " + std::to_string(l.rank) + " on host " + l.host + " was lost (" +
                  l.what + "); " + what_then);
  return out;
}

bool WorkQueue::is_lost(int rank) const {
  return std::any_of(lost_.begin(), lost_.end(), [&](const LostRank& l) { return l.rank == rank; });
}

QueueStats WorkQueue::run(std::size_t count, const std::function<Bytes(std::size_t)>& task_payload,
                          const std::function<void(std::size_t, Reader&)>& take_result,
                          const std::function<void(std::size_t)>& run_locally) {
  QueueStats stats;
  Outbox out(session_, options_.survive_loss);
  const int workers = session_.size() - 1;
  struct Worker {
    std::deque<std::size_t> holding;  // the tasks handed to it and not yet answered
    Clock::time_point heard;          // the last result, or the first task handed to it idle
  };
  std::vector<Worker> state(static_cast<std::size_t>(session_.size()));
  // The tasks not yet handed out, lowest first; a lost worker's tasks go back to its front.
  std::deque<std::size_t> todo(count);
  for (std::size_t i = 0; i < count; ++i) todo[i] = i;
  std::size_t done = 0;
  Incoming in;
  Idle idle;
  Heartbeat heartbeat(session_, options_.timeout_s);
  const auto live_workers = [&] {
    int live = 0;
    for (int r = 1; r <= workers; ++r) live += is_lost(r) ? 0 : 1;
    return live;
  };
  // A lost worker (only when the run survives losses; otherwise WorkerLost propagates): its tasks
  // are handed out again, to the ranks left or to rank 0, and nothing more is sent to it.
  const auto lose_worker = [&](int rank, const std::string& what) {
    record_loss(rank, what);
    Worker& w = state[static_cast<std::size_t>(rank)];
    todo.insert(todo.begin(), w.holding.begin(), w.holding.end());
    std::sort(todo.begin(), todo.end());
    w.holding.clear();
    out.forget(rank);
  };
  const auto guarded = [&](auto&& step) {
    try {
      step();
    } catch (const WorkerLost& loss) {
      if (!options_.survive_loss) throw;
      lose_worker(loss.rank(), loss.reason());
    }
  };
  while (done < count) {
    guarded([&] { out.progress(); });
    guarded([&] { heartbeat(out, [this](int r) { return is_lost(r); }); });
    // Every result that has arrived, then the free workers' next tasks, then one task here.
    while (poll(MPI_ANY_SOURCE, in)) {
      if (is_lost(in.source)) continue;  // taken for lost: its tasks were handed out again
      Worker& w = state[static_cast<std::size_t>(in.source)];
      if (in.tag == kAlive) {  // still at work on what it holds
        w.heard = Clock::now();
        continue;
      }
      if (in.tag == kFailure)
        throw RunError("MPI rank " + std::to_string(in.source) + " on host " +
                       session_.host_of(in.source) + ": " + failure_text(in));
      if (in.tag != kResult || w.holding.empty())
        throw RunError("MPI rank " + std::to_string(in.source) +
                       " sent a message out of turn (tag " + std::to_string(in.tag) + ")");
      stats.bytes_received += in.payload.size();
      Reader r(in.payload, in.source);
      const std::uint64_t index = r.u64();
      const auto held = std::find(w.holding.begin(), w.holding.end(), index);
      if (index >= count || held == w.holding.end())
        throw RunError("MPI rank " + std::to_string(in.source) + " answered task " +
                       std::to_string(index) + " of " + std::to_string(count) +
                       ", which it did not hold");
      take_result(index, r);
      r.expect_end();
      idle.reset();
      w.holding.erase(held);
      w.heard = Clock::now();
      ++done;
    }
    const int live = live_workers();
    const bool local = options_.root_evaluates || live == 0;
    const std::size_t evaluating = static_cast<std::size_t>(live) + (local ? 1 : 0);
    // A second task in flight only while more tasks are left than ranks evaluate: the last ones
    // go to whoever is free, not into the queue of a busy worker (with 4 slices and rank 0
    // evaluating, prefetching gave the worker 3 and rank 0 1).
    for (std::size_t k = 0; k < options_.in_flight && !todo.empty(); ++k)
      for (int rank = 1; rank <= workers && !todo.empty(); ++rank) {
        if (k > 0 && todo.size() <= evaluating) break;
        Worker& w = state[static_cast<std::size_t>(rank)];
        if (is_lost(rank) || w.holding.size() > k) continue;
        if (w.holding.empty()) w.heard = Clock::now();
        const std::size_t task = todo.front();
        todo.pop_front();
        w.holding.push_back(task);
        ++stats.tasks_remote;
        guarded([&] { out.send(rank, kTask, framed(task, task_payload(task))); });
      }
    if (local && !todo.empty()) {
      const std::size_t task = todo.front();
      todo.pop_front();
      run_locally(task);
      ++done;
      ++stats.tasks_local;
      idle.reset();
      continue;
    }
    if (done == count) break;
    const auto now = Clock::now();
    for (int rank = 1; rank <= workers; ++rank) {
      const Worker& w = state[static_cast<std::size_t>(rank)];
      if (!is_lost(rank) && !w.holding.empty() &&
          std::chrono::duration<double>(now - w.heard).count() > options_.timeout_s) {
        const std::size_t n = w.holding.size();
        guarded([&] {
          out.lost(rank, "no answer within " + format_number(options_.timeout_s) +
                             " s (--worker-timeout); it holds " + std::to_string(n) +
                             (n == 1 ? " task" : " tasks"));
        });
      }
    }
    idle();
  }
  out.drain(options_.timeout_s);
  stats.bytes_sent = out.sent();
  return stats;
}

void set_waiting_for(const Session& session, int threads_per_rank) {
  const auto cores = static_cast<std::int64_t>(std::thread::hardware_concurrency());
  const std::int64_t threads =
      static_cast<std::int64_t>(session.ranks_on_host()) * std::max(1, threads_per_rank);
  g_yield_us = cores > 0 && threads <= cores ? 50'000 : 1'000;
}

void serve(Session& session, const WorkerHandlers& handlers) {
  Incoming in;
  Idle idle;
  RootWatch& watch = root_watch();
  watch.heard_now();
  for (;;) {
    if (!poll(0, in)) {
      watch.give_up_if_silent(session);
      idle();
      continue;
    }
    watch.heard_now();
    if (in.tag == kAlive) continue;
    if (in.tag == kQuit) {
      if (!in.payload.empty() && in.payload[0] == kQuitFailed) session.abandon();
      if (!in.payload.empty() && in.payload[0] == kQuitLost) session.leave_without_finalize();
      return;
    }
    Bytes reply;
    int tag = in.tag == kSetup ? kSetup : kResult;
    try {
      if (in.tag == kSetup) {
        Reader r(in.payload, 0);
        watch.limit_s = r.f64();
        reply = handlers.setup(std::span<const char>(in.payload).subspan(sizeof(double)));
      } else if (in.tag == kTask) {
        Reader r(in.payload, 0);
        const std::uint64_t index = r.u64();
        reply = framed(index, handlers.task(std::span<const char>(in.payload).subspan(8)));
      } else {
        throw RunError("an unknown message (tag " + std::to_string(in.tag) + ") from rank 0");
      }
    } catch (const std::exception& e) {
      const std::string text = e.what();
      reply.assign(text.begin(), text.end());
      tag = kFailure;
    }
    // The task's own length is no silence of rank 0's: counted again from its end.
    watch.heard_now();
    send_to_root(session, reply, tag);
    idle.reset();
  }
}

AliveSignal::AliveSignal(Session& session, double every_s) : session_(session), every_s_(every_s) {}

void AliveSignal::operator()() {
  if (session_.rank() == 0) return;  // rank 0 running a task itself has no one to tell
  const double now = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  if (now - last_s_ < every_s_) return;
  last_s_ = now;
  MPI_Send(nullptr, 0, MPI_BYTE, 0, kAlive, MPI_COMM_WORLD);
  // A long task (a campaign's run) hears rank 0 here too, so a lost rank 0 ends it midway.
  RootWatch& watch = root_watch();
  watch.take_alive();
  watch.give_up_if_silent(session_);
}

}  // namespace tuner::mpi
