// The MPI transport under mpirun: the framing is exact, the work queue hands out every task
// once and takes its result by index, with rank 0 evaluating or not, and a worker that stops
// answering is lost by rank and host within the timeout. A plain program (every rank runs it):
// rank 0 checks and the exit status says whether every check held. A worker inside a task longer
// than the timeout that says it is at work (AliveSignal) is not lost.
//   mpirun -np 3 --oversubscribe mpi_work_queue_test queue|timeout
#include "tuner/mpi/work_queue.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <thread>

#include "support/bits.hpp"

namespace {

using namespace tuner::mpi;

int failures = 0;

void check(bool ok, const std::string& what) {
  if (!ok) {
    std::cerr << "FAILED: " << what << '\n';
    ++failures;
  }
}

bool same_bits(double a, double b) {
  return tuner::test_support::bits_of(a) == tuner::test_support::bits_of(b);
}

void framing_round_trip() {
  tuner::EpisodeResult e;
  e.status = tuner::EpisodeStatus::fell;
  e.end_time = 0.1 + 0.2;
  e.steps = 12345;
  e.metrics.ise = std::nextafter(1.0, 2.0);
  e.metrics.iae = -0.0;
  e.metrics.itae = std::numeric_limits<double>::denorm_min();
  e.metrics.settling_time = 1.0 / 3.0;
  e.metrics.max_abs_u = std::numeric_limits<double>::infinity();
  e.metrics.final_abs_error = std::numeric_limits<double>::quiet_NaN();
  e.message = std::string("a\0b", 3);
  Writer w;
  write_episode(w, e);
  write_episode(w, tuner::EpisodeResult{});
  const Bytes bytes = w.take();
  Reader r(bytes, 0);
  const tuner::EpisodeResult back = read_episode(r);
  const tuner::EpisodeResult empty = read_episode(r);
  r.expect_end();
  check(back.status == e.status && back.steps == e.steps && back.message == e.message,
        "status, steps and message round-trip");
  check(same_bits(back.end_time, e.end_time) && same_bits(back.metrics.ise, e.metrics.ise) &&
            same_bits(back.metrics.iae, e.metrics.iae) &&
            same_bits(back.metrics.itae, e.metrics.itae) &&
            same_bits(back.metrics.max_abs_u, e.metrics.max_abs_u) &&
            same_bits(back.metrics.final_abs_error, e.metrics.final_abs_error),
        "every double round-trips bit for bit");
  check(back.metrics.settling_time && same_bits(*back.metrics.settling_time, 1.0 / 3.0) &&
            !back.metrics.overshoot && !empty.metrics.settling_time,
        "optional metrics round-trip, set and unset");
  bool threw = false;
  try {
    Reader short_reader(std::span<const char>(bytes).first(10), 2);
    read_episode(short_reader);
  } catch (const tuner::RunError& error) {
    threw = std::string(error.what()).find("rank 2") != std::string::npos;
  }
  check(threw, "a truncated message is a RunError naming the rank");
}

// A worker's task: payload [index as double][sleep ms]; answers index^2 and its rank. A negative
// sleep is spent at work that says so (AliveSignal) every 20 ms.
WorkerHandlers handlers(Session& s, int rank) {
  WorkerHandlers h;
  h.setup = [rank](std::span<const char> p) {
    Writer w;
    w.u64(p.size());
    w.u64(static_cast<std::uint64_t>(rank));
    return w.take();
  };
  h.task = [&s, rank](std::span<const char> p) {
    Reader r(p, 0);
    const double x = r.f64();
    const double ms = r.f64();
    if (ms >= 0.0) {
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(ms));
    } else {
      AliveSignal alive(s, 0.02);
      const auto until =
          std::chrono::steady_clock::now() + std::chrono::duration<double, std::milli>(-ms);
      while (std::chrono::steady_clock::now() < until) {
        alive();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    }
    Writer w;
    w.f64(x * x);
    w.u64(static_cast<std::uint64_t>(rank));
    return w.take();
  };
  return h;
}

void queue(Session& s, WorkQueue& q, bool root_evaluates) {
  q.set_root_evaluates(root_evaluates);
  const std::vector<Bytes> replies = q.setup(Bytes(7, 'x'));
  for (int r = 1; r < s.size(); ++r) {
    Reader rr(replies[static_cast<std::size_t>(r)], r);
    check(rr.u64() == 7 && rr.u64() == static_cast<std::uint64_t>(r),
          "every worker answers the setup with its own reply");
  }
  const std::size_t n = 40;
  std::vector<double> results(n, -1.0);
  std::vector<int> seen(n, 0), by_rank(static_cast<std::size_t>(s.size()), 0);
  const QueueStats stats = q.run(
      n,
      [](std::size_t i) {
        Writer w;
        w.f64(static_cast<double>(i));
        w.f64(static_cast<double>(i % 3));  // uneven tasks
        return w.take();
      },
      [&](std::size_t i, Reader& r) {
        results[i] = r.f64();
        ++seen[i];
        ++by_rank[r.u64()];
      },
      [&](std::size_t i) {
        results[i] = static_cast<double>(i * i);
        ++seen[i];
        ++by_rank[0];
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      });
  for (std::size_t i = 0; i < n; ++i) {
    check(seen[i] == 1, "task " + std::to_string(i) + " ran once");
    check(results[i] == static_cast<double>(i * i), "task " + std::to_string(i) + "'s result");
  }
  check((by_rank[0] > 0) == root_evaluates, "rank 0 evaluates exactly when asked to");
  for (int r = 1; r < s.size(); ++r)
    check(by_rank[static_cast<std::size_t>(r)] > 0, "worker " + std::to_string(r) + " got work");
  check(stats.tasks_local + stats.tasks_remote == n, "the stats count every task");
  check(stats.bytes_sent == stats.tasks_remote * (8 + 16), "bytes sent: index and payload");
}

// Tasks three times as long as the timeout, whose workers say they are at work: none is lost.
void alive(WorkQueue& q) {
  q.set_root_evaluates(false);
  q.set_timeout(0.5);
  std::vector<double> results(4, -1.0);
  try {
    q.run(
        results.size(),
        [](std::size_t i) {
          Writer w;
          w.f64(static_cast<double>(i));
          w.f64(-1200.0);
          return w.take();
        },
        [&](std::size_t i, Reader& r) {
          results[i] = r.f64();
          r.u64();
        },
        [](std::size_t) {});
  } catch (const WorkerLost& lost) {
    check(false, std::string("a worker at work is not lost: ") + lost.what());
  }
  for (std::size_t i = 0; i < results.size(); ++i)
    check(results[i] == static_cast<double>(i * i), "long task " + std::to_string(i) + " done");
}

void timeout(Session& s) {
  WorkQueue q(s,
              {.timeout_s = 0.5, .root_evaluates = false, .in_flight = 1, .survive_loss = false});
  const auto start = std::chrono::steady_clock::now();
  std::string what;
  try {
    q.run(
        4,
        [](std::size_t i) {
          Writer w;
          w.f64(static_cast<double>(i));
          w.f64(i == 1 ? 3000.0 : 1.0);  // task 1 hangs for 3 s
          return w.take();
        },
        [](std::size_t, Reader& r) {
          r.f64();
          r.u64();
        },
        [](std::size_t) {});
  } catch (const WorkerLost& lost) {
    what = lost.what();
  }
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  check(what.find("MPI rank 2 on host " + s.host_of(2) + ": no answer within 0.5 s") == 0,
        "the silent worker is named with its host: '" + what + "'");
  check(took < 2.0, "lost within the timeout, not after the task: " + std::to_string(took) + " s");
  check(s.abandoned(), "the session is abandoned");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "queue";
  Session& s = Session::get();
  if (s.rank() != 0) {
    serve(s, handlers(s, s.rank()));
    return s.abandoned() ? 3 : 0;  // as the tuner's workers: a 0 without MPI_Finalize is improper
  }
  if (s.size() < 3) {
    std::cerr << "run with at least 3 ranks\n";
    return 2;
  }
  framing_round_trip();
  if (mode == "timeout") {
    timeout(s);
  } else {
    WorkQueue q(s, {.timeout_s = 30.0, .root_evaluates = true, .in_flight = 2});
    queue(s, q, true);
    queue(s, q, false);
    alive(q);
  }
  std::cerr << (failures ? "FAILED " : "passed ") << mode << '\n';
  s.set_exit_status(failures ? 1 : 0);  // the timeout mode abandons the session
  return failures ? 1 : 0;
}
