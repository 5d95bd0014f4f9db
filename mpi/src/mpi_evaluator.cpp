#include "tuner/mpi/mpi_evaluator.hpp"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "tuner/problem_description.hpp"

namespace tuner::mpi {

namespace {

// A rank's threads when --threads is not given: its share of its host's cores. A launcher that
// binds each rank to cores of its own (mpirun's default at 2 ranks) has given it a CPU mask
// smaller than the host, which oneTBB's default concurrency already follows. Unbound ranks
// (`--bind-to none`, an oversubscribed mpirun, srun without binding) would each start a thread
// per core of the host: -np 2 on 2 cores ran 4 threads, 10 % slower than one each.
int default_rank_threads(const Session& session) {
  const int visible = tbb::info::default_concurrency();
  const auto host_cores = static_cast<int>(std::thread::hardware_concurrency());
  if (host_cores == 0 || visible < host_cores) return visible;
  return std::max(1, visible / session.ranks_on_host());
}

}  // namespace

class Arena {
 public:
  Arena(int threads, const Session& session)
      : threads_(resolved(threads, session)), arena_(threads_) {
    set_waiting_for(session, threads_);
  }
  // The threads an arena asked for `threads` runs (0: the rank's share of its host).
  static int resolved(int threads, const Session& session) {
    return threads > 0 ? std::min(threads, tbb::info::default_concurrency())
                       : default_rank_threads(session);
  }
  int threads() const { return threads_; }
  template <class F>
  void run(F&& f) {
    arena_.execute(std::forward<F>(f));
  }

 private:
  int threads_;
  tbb::task_arena arena_;
};

std::size_t slice_size(std::size_t candidates, std::size_t evaluating_ranks) {
  const std::size_t width = lane_group_size();
  const std::size_t ranks = std::max<std::size_t>(1, evaluating_ranks);
  // About eight slices per evaluating rank, so that uneven episodes balance...
  const std::size_t per_slice =
      std::max<std::size_t>(1, (candidates + 8 * ranks - 1) / (8 * ranks));
  const std::size_t balanced = (per_slice + width - 1) / width * width;
  // ...but two lanes' worth where every rank still gets a slice: a rank's lanes take the next
  // candidate of its slice as soon as an episode ends, and a slice of one lane width has none
  // to take (-np 2 on a 30-candidate swarm: lane efficiency 0.79 with slices of 8, 0.82 of 16).
  const std::size_t refilled = 2 * width;
  if (balanced < refilled && (candidates + refilled - 1) / refilled >= ranks) return refilled;
  return balanced;
}

std::vector<std::size_t> deal_slices(std::span<const std::size_t> expected_steps, std::size_t cases,
                                     std::size_t candidates, std::size_t size) {
  const std::size_t tasks = size == 0 ? 0 : (candidates + size - 1) / size;
  if (tasks < 2 || cases == 0 || expected_steps.size() != candidates * cases) return {};
  std::vector<std::size_t> dealt(candidates);
  std::vector<std::size_t> load(tasks, 0), filled(tasks, 0);
  for (std::size_t k = 0; k < candidates; ++k) {
    std::size_t steps = 0;
    for (std::size_t j = 0; j < cases; ++j) steps += expected_steps[k * cases + j];
    std::size_t to = tasks;
    for (std::size_t t = 0; t < tasks; ++t) {
      const std::size_t room = std::min(candidates, (t + 1) * size) - t * size;
      if (filled[t] < room && (to == tasks || load[t] < load[to])) to = t;
    }
    dealt[to * size + filled[to]++] = k;
    load[to] += steps;
  }
  return dealt;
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

void MpiEvaluator::run_jobs(std::span<const std::function<void()>> jobs) {
  arena_->run([&] { run_jobs_in_parallel(jobs); });
}

MpiEvaluator::MpiEvaluator(WorkQueue& queue, int threads, nlohmann::json request)
    : queue_(queue),
      request_(std::move(request)),
      arena_(std::make_unique<Arena>(threads, Session::get())) {
  threads_ = arena_->threads();
  const Session& s = Session::get();
  info_.ranks = s.size();
  info_.hosts = s.hosts();
  info_.root_evaluates = queue.options().root_evaluates;
  info_.threads_per_rank.assign(static_cast<std::size_t>(s.size()), 0);
  info_.threads_per_rank[0] = info_.root_evaluates ? threads_ : 0;
}

void MpiEvaluator::prepare(const PluginRegistry& registry, const ProblemDescription& description) {
  prepare_with(build_evaluation_problem(registry, description),
               description_payload(request_, description));
}

void MpiEvaluator::prepare_local(EvaluationProblem) {
  throw UsageError(
      "the MPI evaluator sends its workers a problem description; a problem built from objects "
      "in this process cannot be sent (use the tbb evaluator)");
}

void MpiEvaluator::prepare_with(EvaluationProblem problem, const Bytes& setup) {
  set_problem(std::move(problem));
  grouping_.reset();
  const std::vector<Bytes> replies = queue_.setup(setup);
  for (int r = 1; r < info_.ranks; ++r) {
    Reader reader(replies[static_cast<std::size_t>(r)], r);
    info_.threads_per_rank[static_cast<std::size_t>(r)] = static_cast<int>(reader.u64());
    reader.expect_end();
  }
}

MpiEvaluator::~MpiEvaluator() = default;

void MpiEvaluator::evaluate_batch(const Batch& batch, BatchResult& result) {
  const EvaluationProblem& problem = this->problem();
  // The lane groups as the oneTBB backend forms them, so that every group, and so every result,
  // is the same at any rank count.
  const Batch& arranged = grouping_.arrange(problem, batch);
  const std::size_t cases = problem.cases.size();
  const std::size_t n = arranged.size();
  result.episodes.resize(n * cases);
  const std::size_t ranks =
      static_cast<std::size_t>(queue_.workers()) + (queue_.options().root_evaluates ? 1 : 0);
  const std::size_t size = slice_size(n, ranks);
  const std::vector<std::size_t> dealt = deal_slices(grouping_.expected_steps(), cases, n, size);
  if (!dealt.empty()) {
    dealt_.resize(n, arranged.dim());
    for (std::size_t k = 0; k < n; ++k)
      std::ranges::copy(arranged.row(dealt[k]), dealt_.row(k).begin());
  }
  const Batch& candidates = dealt.empty() ? arranged : dealt_;
  const std::size_t tasks = (n + size - 1) / size;
  const auto begin_of = [&](std::size_t t) { return t * size; };
  const auto end_of = [&](std::size_t t) { return std::min(n, (t + 1) * size); };
  // What each slice's lanes paid, by slice (a slice evaluated twice, after a lost worker, counts
  // once).
  std::vector<std::size_t> lane_steps(tasks, 0);
  const QueueStats stats = queue_.run(
      tasks, [&](std::size_t t) { return slice_payload(candidates, begin_of(t), end_of(t)); },
      [&](std::size_t t, Reader& r) {
        for (std::size_t k = begin_of(t) * cases; k < end_of(t) * cases; ++k)
          result.episodes[k] = read_episode(r);
        lane_steps[t] = r.u64();
      },
      [&](std::size_t t) {
        const std::span<EpisodeResult> out(result.episodes.data() + begin_of(t) * cases,
                                           (end_of(t) - begin_of(t)) * cases);
        arena_->run([&] {
          lane_steps[t] = evaluate_slice(problem, candidates, begin_of(t), end_of(t), out);
        });
      });
  info_.last_batch_bytes_sent = stats.bytes_sent;
  info_.last_batch_bytes_received = stats.bytes_received;
  result.lane_steps = 0;
  for (std::size_t paid : lane_steps) result.lane_steps += paid;
  if (!dealt.empty()) {  // back in the arranged order
    undealt_.resize(n * cases);
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t j = 0; j < cases; ++j)
        undealt_[dealt[k] * cases + j] = std::move(result.episodes[k * cases + j]);
    std::swap(result.episodes, undealt_);
  }
  grouping_.finish(problem, result);
  combine_costs(problem, result);
}

void serve_evaluations(Session& session, const SetupHandler& setup) {
  std::optional<Arena> arena;  // made at setup, with the threads rank 0 asks for
  const EvaluationProblem* problem = nullptr;
  std::vector<EpisodeResult> episodes;
  Batch slice;
  WorkerHandlers handlers;
  handlers.setup = [&](std::span<const char> payload) {
    problem = nullptr;
    const int threads = setup(payload, problem);
    if (!arena || arena->threads() != Arena::resolved(threads, session))
      arena.emplace(threads, session);
    Writer w;
    w.u64(static_cast<std::uint64_t>(arena->threads()));
    return w.take();
  };
  handlers.task = [&](std::span<const char> payload) {
    if (problem == nullptr || !arena) throw RunError("this rank has no problem to evaluate");
    Reader r(payload, 0);
    const std::size_t begin = r.u64(), end = r.u64(), dim = r.u64();
    if (end < begin || dim == 0 || r.remaining() != (end - begin) * dim * sizeof(double))
      throw RunError("a malformed slice from rank 0");
    // The slice as a batch of its own (a candidate's result depends on it alone).
    slice.resize(end - begin, dim);
    for (std::size_t i = 0; i < end - begin; ++i) r.f64s(slice.row(i));
    episodes.resize((end - begin) * problem->cases.size());
    std::size_t lane_steps = 0;
    arena->run([&] { lane_steps = evaluate_slice(*problem, slice, 0, end - begin, episodes); });
    // The reply: the slice's episodes, then what its lanes paid.
    Writer w;
    for (const EpisodeResult& e : episodes) write_episode(w, e);
    w.u64(lane_steps);
    return w.take();
  };
  serve(session, handlers);
}

Bytes description_payload(const nlohmann::json& request, const ProblemDescription& description) {
  const std::string text =
      nlohmann::json{{"request", request}, {"problem", to_json(description)}}.dump();
  return Bytes(text.begin(), text.end());
}

std::pair<nlohmann::json, ProblemDescription> read_description_payload(std::span<const char> setup,
                                                                       const std::string& where) {
  const nlohmann::json doc = nlohmann::json::parse(setup.begin(), setup.end(), nullptr, false);
  if (!doc.is_object() || !doc.contains("request") || !doc["request"].is_object() ||
      !doc.contains("problem"))
    throw RunError(where +
                   " is not {\"request\": {...}, \"problem\": ...} (another tuner on rank 0?)");
  return {doc["request"], problem_description_from_json(doc["problem"], where + ": problem")};
}

}  // namespace tuner::mpi
