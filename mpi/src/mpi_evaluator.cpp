#include "tuner/mpi/mpi_evaluator.hpp"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>

namespace tuner::mpi {

class Arena {
 public:
  explicit Arena(int threads)
      : threads_(threads > 0 ? std::min(threads, tbb::info::default_concurrency())
                             : tbb::info::default_concurrency()),
        arena_(threads_) {}
  int threads() const { return threads_; }
  template <class F>
  void run(F&& f) {
    arena_.execute(std::forward<F>(f));
  }

 private:
  int threads_;
  tbb::task_arena arena_;
};

namespace {
// Candidates evaluated together (lanes); 1 until the core evaluates in lane groups.
constexpr std::size_t kLaneGroup = 1;
}  // namespace

std::size_t slice_size(std::size_t candidates, std::size_t evaluating_ranks) {
  const std::size_t slices = std::max<std::size_t>(1, 4 * evaluating_ranks);
  const std::size_t size = std::max<std::size_t>(1, (candidates + slices - 1) / slices);
  return (size + kLaneGroup - 1) / kLaneGroup * kLaneGroup;
}

void evaluate_range(const EvaluationProblem& problem, const Batch& candidates, std::size_t begin,
                    std::size_t end, std::span<EpisodeResult> out) {
  const std::size_t cases = problem.cases.size();
  // One episode per task, as the oneTBB backend: episodes are long and uneven.
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, (end - begin) * cases, 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t task = range.begin(); task != range.end(); ++task)
          out[task] = evaluate_episode(problem, candidates.row(begin + task / cases),
                                       problem.cases[task % cases]);
      },
      tbb::simple_partitioner());
}

namespace {

// A task: [begin][end][dim][the slice's candidates, row-major].
Bytes slice_payload(const Batch& candidates, std::size_t begin, std::size_t end) {
  Writer w;
  w.u64(begin);
  w.u64(end);
  w.u64(candidates.dim());
  for (std::size_t i = begin; i < end; ++i) w.f64s(candidates.row(i));
  return w.take();
}

}  // namespace

MpiEvaluator::MpiEvaluator(WorkQueue& queue, int threads, const Bytes& setup)
    : queue_(queue), arena_(std::make_unique<Arena>(threads)) {
  threads_ = arena_->threads();
  const Session& s = Session::get();
  info_.ranks = s.size();
  info_.hosts = s.hosts();
  info_.root_evaluates = queue.options().root_evaluates;
  info_.threads_per_rank.assign(static_cast<std::size_t>(s.size()), 0);
  info_.threads_per_rank[0] = info_.root_evaluates ? threads_ : 0;
  const std::vector<Bytes> replies = queue_.setup(setup);
  for (int r = 1; r < s.size(); ++r) {
    Reader reader(replies[static_cast<std::size_t>(r)], r);
    info_.threads_per_rank[static_cast<std::size_t>(r)] = static_cast<int>(reader.u64());
    reader.expect_end();
  }
}

MpiEvaluator::~MpiEvaluator() = default;

void MpiEvaluator::evaluate_batch(const EvaluationProblem& problem, const Batch& candidates,
                                  BatchResult& result) {
  const std::size_t cases = problem.cases.size();
  const std::size_t n = candidates.size();
  result.episodes.resize(n * cases);
  const std::size_t ranks =
      static_cast<std::size_t>(queue_.workers()) + (queue_.options().root_evaluates ? 1 : 0);
  const std::size_t size = slice_size(n, ranks);
  const std::size_t tasks = (n + size - 1) / size;
  const auto begin_of = [&](std::size_t t) { return t * size; };
  const auto end_of = [&](std::size_t t) { return std::min(n, (t + 1) * size); };
  const QueueStats stats = queue_.run(
      tasks, [&](std::size_t t) { return slice_payload(candidates, begin_of(t), end_of(t)); },
      [&](std::size_t t, Reader& r) {
        for (std::size_t k = begin_of(t) * cases; k < end_of(t) * cases; ++k)
          result.episodes[k] = read_episode(r);
      },
      [&](std::size_t t) {
        const std::span<EpisodeResult> out(result.episodes.data() + begin_of(t) * cases,
                                           (end_of(t) - begin_of(t)) * cases);
        arena_->run([&] { evaluate_range(problem, candidates, begin_of(t), end_of(t), out); });
      });
  info_.last_batch_bytes_sent = stats.bytes_sent;
  info_.last_batch_bytes_received = stats.bytes_received;
  combine_costs(problem, result);
}

void serve_evaluations(Session& session, const EvaluationProblem* problem, int threads,
                       const std::function<std::string(std::span<const char>)>& check_setup) {
  Arena arena(threads);
  std::vector<EpisodeResult> episodes;
  Batch slice;
  WorkerHandlers handlers;
  handlers.setup = [&](std::span<const char> payload) {
    const std::string differs = check_setup(payload);
    if (!differs.empty()) throw RunError(differs);
    Writer w;
    w.u64(static_cast<std::uint64_t>(arena.threads()));
    return w.take();
  };
  handlers.task = [&](std::span<const char> payload) {
    if (problem == nullptr) throw RunError("this rank has no problem to evaluate");
    Reader r(payload, 0);
    const std::size_t begin = r.u64(), end = r.u64(), dim = r.u64();
    if (end < begin || dim == 0 || r.remaining() != (end - begin) * dim * sizeof(double))
      throw RunError("a malformed slice from rank 0");
    slice.resize(end - begin, dim);
    for (std::size_t i = 0; i < end - begin; ++i) r.f64s(slice.row(i));
    const std::size_t cases = problem->cases.size();
    episodes.resize((end - begin) * cases);
    arena.run([&] { evaluate_range(*problem, slice, 0, end - begin, episodes); });
    Writer w;
    for (const EpisodeResult& e : episodes) write_episode(w, e);
    return w.take();
  };
  serve(session, handlers);
}

}  // namespace tuner::mpi
