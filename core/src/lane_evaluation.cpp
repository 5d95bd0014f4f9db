// The lane runner: one scenario's candidates through kLaneWidth lanes, each lane's result what
// run_episode would give its candidate (the same order of checks, the same messages), a lane
// taking the next candidate as soon as its episode ends; and the fallback to the scalar path.
#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "episode_support.hpp"
#include "lane_metrics.hpp"
#include "lane_queue.hpp"
#include "lane_vectors.hpp"
#include "tuner/error.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/lanes.hpp"

namespace tuner {

PlantLanes::~PlantLanes() = default;
ControllerLanes::~ControllerLanes() = default;

const PlantLanes* Plant::lanes() const { return nullptr; }

std::unique_ptr<ControllerLanes> ControllerFactory::create_lanes(
    const ControllerSetup& /*setup*/) const {
  return nullptr;
}

std::size_t lane_group_size() { return kLaneWidth; }

namespace {

// What the engine writes into a lane kernel's outputs before each call: a NaN whose payload no
// arithmetic on the lanes' finite inputs produces, so that an active lane still holding it after
// the call is one the kernel did not write. Without the check such a lane keeps the previous
// step's value and gives a cost that looks right but is not.
constexpr std::uint64_t kUnwrittenBits = 0x7ff8'dead'0000'1a9eULL;

bool unwritten(double v) { return std::bit_cast<std::uint64_t>(v) == kUnwrittenBits; }

using namespace detail::lane_vectors;

// Only the active lanes (`active`: a lane's bits set): the others keep the finite, harmless
// values the kernels are promised. Bitwise on the lanes, which vectorizes.
[[gnu::always_inline]] inline void fill_unwritten(LaneValues& values, LaneBits active) {
  const LaneBits v = (LaneBits)ld(values);
  st(values,
     (Lanes)((v & ~active) | ((LaneBits{} + static_cast<long long>(kUnwrittenBits)) & active)));
}

// A lane kernel that left an active lane unwritten: the run ends (exit 3), since its other
// results cannot be trusted either. Not caught by the scalar fallback below.
class LaneKernelFault final : public RunError {
 public:
  LaneKernelFault(const std::string& plugin, const char* entry, std::size_t lane)
      : RunError(plugin + ", lanes " + entry + "(): did not write lane " + std::to_string(lane) +
                 " of the group (every active lane's output must be written)") {}
};

// What the lanes of one scenario run: candidates taken one at a time, the longest expected first,
// from a queue that several threads may share, each candidate's result written to its own slot.
class LaneQueue {
 public:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  virtual ~LaneQueue() = default;
  // The next candidate's row in the batch, or kNone when none is left.
  virtual std::size_t take() = 0;
  virtual void write(std::size_t row, EpisodeResult&& result) = 0;
};

// The lanes of one scenario, with the per-lane bookkeeping of run_episode: each lane runs one
// candidate's episode at that episode's own time, and the next candidate of the queue as soon as
// it ends (a refill), until the queue is empty and every lane has ended.
class LaneRun {
 public:
  LaneRun(const EvaluationProblem& problem, const Plant& plant, const Scenario& scenario,
          const Batch& candidates)
      : problem_(problem),
        plant_(plant),
        scenario_(scenario),
        candidates_(candidates),
        steps_(scenario.steps()),
        at_(detail::state_indices(plant.shape())),
        states_{LaneState(plant.shape().size()), LaneState(plant.shape().size())},
        metrics_{detail::make_accumulator(scenario, plant.shape())},
        sums_(metrics_) {
    // An empty initial state is the plant's operating point, as in run_episode; one of another
    // size is refused there, so here it sends the candidates to the scalar path.
    if (!scenario.initial.empty() && scenario.initial.size() != s().size())
      throw std::length_error("the initial state does not fit the plant");
    initial_ = scenario.initial.empty() ? plant.shape().operating_point : scenario.initial;
    tabled_ = steps_ < kMaxTabledSamples;
    row_.fill(LaneQueue::kNone);
    for (std::size_t l = 0; l < kLaneWidth; ++l) s().set_lane(l, plant.shape().operating_point);
  }

  // Throws what the plugins throw; the caller then runs in_flight() again.
  void run(const PlantLanes& plant_lanes, ControllerLanes& controller, LaneQueue& queue) {
    if (std::exception_ptr thrown = run_steps(plant_lanes, controller, queue))
      std::rethrow_exception(thrown);
  }

  // The steps, compiled for AVX-512F, AVX2 and the baseline (the per-lane bookkeeping in the
  // widest registers). What the plugins throw is caught here and returned: GCC 12 gives a call
  // through a target_clones dispatcher no unwind path, so an exception leaving a clone would end
  // the process. Not under ThreadSanitizer: this clone's dispatcher, local to the library, is
  // resolved while the library loads, before TSan's runtime is up, and its instrumented code
  // crashes there.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__)
  __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
  std::exception_ptr
  run_steps(const PlantLanes& plant_lanes, ControllerLanes& controller, LaneQueue& queue) noexcept {
    try {
      step_lanes(plant_lanes, controller, queue);
    } catch (...) {
      return std::current_exception();
    }
    return nullptr;
  }

  // Every lane's episodes, a step of the group at a time, until the queue is empty and every
  // lane has ended.
  [[gnu::always_inline]] void step_lanes(const PlantLanes& plant_lanes, ControllerLanes& controller,
                                         LaneQueue& queue) {
    const double dt = scenario_.dt;
    while (refill(controller, queue)) {
      lane_inputs();
      fill_unwritten(commanded_, ld(active_bits_));
      controller.update(t_, s(), ref_, active_, commanded_);
      limit_commands(plant_lanes, queue);
      if (active_count_ == 0) continue;  // ended lanes take the next candidates
      const LaneValues& y = s()[at_.tracked];
      LaneValues e;
      for (std::size_t l = 0; l < kLaneWidth; ++l) e[l] = ref_.value[l] - y[l];
      sums_.add(t_, dt, e, y, s()[at_.watched], u_, commanded_);
      LaneState& next = states_[1 - current_];
      const LaneBits active = ld(active_bits_);
      for (std::size_t i = 0; i < s().size(); ++i) fill_unwritten(next[i], active);
      plant_lanes.step(s(), u_, disturbance_, dt, next);
      lane_steps_ += kLaneWidth;
      current_ = 1 - current_;
      check_steps(queue);
    }
  }

  // The lane-steps paid so far: kLaneWidth per step of the plant's lanes, idle lanes included.
  std::size_t lane_steps() const { return lane_steps_; }
  // Whether the lanes wrote a result (a candidate's episode or its refusal).
  bool wrote() const { return wrote_; }
  // The candidates whose episodes had begun and not ended (when run threw).
  std::vector<std::size_t> in_flight() const {
    std::vector<std::size_t> rows;
    for (std::size_t l = 0; l < kLaneWidth; ++l)
      if (active_[l]) rows.push_back(row_[l]);
    return rows;
  }

 private:
  LaneState& s() { return states_[current_]; }
  const LaneState& s() const { return states_[current_]; }

  // Each lane's time, reference and disturbance at its own step k_[l]. From the tables every lane
  // reads one (an idle lane's k_ is 0 or a sample its last episode reached, so its values are
  // finite), which is branch-free; past them only the active lanes call the functions.
  [[gnu::always_inline]] void lane_inputs() {
    const double dt = scenario_.dt;
    if (!tabled_) {
      for (std::size_t l = 0; l < kLaneWidth; ++l)
        if (active_[l]) {
          t_[l] = static_cast<double>(k_[l]) * dt;
          ref_.set_lane(l, scenario_.reference.at(t_[l]));
          disturbance_[l] = plant_.disturbance(t_[l]);
        }
      return;
    }
    if (max_k_ >= disturbance_at_.size()) extend_samples();
    st(t_, ld(k_as_double_) * dt);  // static_cast<double>(k) * dt, as run_episode's
    if (uniform_) {  // every sample is the first: every lane's inputs are it, written once
      if (!uniform_written_)
        for (std::size_t l = 0; l < kLaneWidth; ++l) {
          ref_.set_lane(l, reference_at_.front());
          disturbance_[l] = disturbance_at_.front();
        }
      uniform_written_ = true;
      return;
    }
    for (std::size_t l = 0; l < kLaneWidth; ++l) {
      const std::size_t k = k_[l];
      ref_.value[l] = reference_at_[k].value;
      ref_.rate[l] = reference_at_[k].rate;
      ref_.acceleration[l] = reference_at_[k].acceleration;
      disturbance_[l] = disturbance_at_[k];
    }
  }

  // The controller's commands through the plant's input limit (its lanes' one call) into u_, 0
  // on idle lanes. A lane whose command is not finite fails (checked on the command, as
  // run_episode does, since a limit would clamp an infinite one), one at its episode's last
  // sample ends; when no lane does either and every input is finite (almost every step) one
  // pass over the lanes finds it.
  [[gnu::always_inline]] void limit_commands(const PlantLanes& plant_lanes, LaneQueue& queue) {
    const std::size_t n = steps_;
    const LaneBits active_bits = ld(active_bits_);
    fill_unwritten(u_, active_bits);
    plant_lanes.limit_input(commanded_, u_);
    const Lanes c = ld(commanded_), u = ld(u_);
    st(u_, (Lanes)((LaneBits)u & active_bits));
    // x - x is +0 (no bit set) for a finite x and NaN otherwise: bits, not comparisons, which
    // GCC turns back into scalar code where several of them meet.
    const LaneBits not_finite = (LaneBits)(c - c) | (LaneBits)(u - u);  // u: unwritten, or NaN
    const Lanes at_last =
        ld(k_as_double_) == static_cast<double>(n) ? ones_where(active_bits) : Lanes{};
    if (!any((Lanes)((not_finite & active_bits) | (LaneBits)at_last))) return;
    const LaneValues& y = s()[at_.tracked];
    const LaneValues& w = s()[at_.watched];
    for (std::size_t l = 0; l < kLaneWidth; ++l) {
      if (!active_[l]) continue;
      const double command = commanded_[l];
      if (!(command - command == 0.0)) {  // the engine's unwritten NaN, or the law's own
        if (unwritten(command)) throw LaneKernelFault(problem_.controller_plugin, "update", l);
        result_[l].status = EpisodeStatus::failed;
        result_[l].message = detail::non_finite_input_message(command, t_[l]);
        u_[l] = 0.0;
        end(l, k_[l], queue);
        continue;
      }
      if (unwritten(u_[l])) throw LaneKernelFault(problem_.plant_plugin, "limit_input", l);
      if (k_[l] == n) {  // the episode's last sample
        lane_metrics(l).finish(t_[l], ref_.value[l] - y[l], y[l], w[l]);
        end(l, k_[l], queue);
      }
    }
  }

  // After a step: every active lane one step on, and the per-lane checks (written, finite, the
  // fall limit, the terminal window) only for the lanes that need them. x - x is 0 for a finite x
  // and NaN otherwise (the engine's unwritten NaN included), so a lane's sum over its states is 0
  // exactly when its new state is finite: one pass over every lane, which vectorizes, flags the
  // lanes that are not, or are past the fall limit; with a terminal window every lane is checked.
  [[gnu::always_inline]] void check_steps(LaneQueue& queue) {
    const Lanes zero{};
    Lanes not_finite = zero;
    for (std::size_t i = 0; i < s().size(); ++i) {
      const Lanes x = ld(s()[i]);
      not_finite += x - x;
    }
    const std::vector<TerminalBound>& bounds = scenario_.terminal_bounds;
    const double limit = scenario_.terminal_limit;
    const LaneValues& watched = s()[at_.watched];
    const Lanes active = ones_where(ld(active_bits_));
    st(k_as_double_, ld(k_as_double_) + active);
    for (std::size_t l = 0; l < kLaneWidth; ++l) k_[l] += active_[l];
    ++max_k_;
    // Bits set where an active lane is not finite or past the limit (a NaN is not below it).
    const Lanes past = abs_of(ld(watched)) < limit ? zero : active;
    const Lanes flagged = (Lanes)(((LaneBits)not_finite & ld(active_bits_)) | (LaneBits)past);
    if (bounds.empty() && !any(flagged)) return;
    for (std::size_t l = 0; l < kLaneWidth; ++l) {
      if (!active_[l] || (bounds.empty() && flagged[l] == 0.0)) continue;
      check_written(l);
      const bool past_limit = std::abs(watched[l]) >= limit;
      const std::size_t outside =
          bounds.empty()
              ? 0
              : detail::outside_bound(bounds, [this, l](std::size_t i) { return s()[i][l]; });
      if (!finite(l) || past_limit || outside < bounds.size())
        fall(l, past_limit || bounds.empty() ? 0 : bounds[outside].condition, queue);
    }
  }

  // Starts the queue's next candidates in idle lanes, while it has any; false once no lane is
  // active (the queue is empty and every episode ended).
  [[gnu::always_inline]] bool refill(ControllerLanes& controller, LaneQueue& queue) {
    if (active_count_ < kLaneWidth && !drained_) fill(controller, queue);
    return active_count_ > 0;
  }

  // The reference and the disturbance at every sample an active lane has reached, made once per
  // runner: each lane reads its own sample instead of calling both per lane and step (the same
  // values: the same functions at the same times k * dt). Made a chunk at a time, so that a batch
  // of early falls does not pay for samples none of its episodes reach.
  void extend_samples() {
    std::size_t last = 0;
    for (std::size_t l = 0; l < kLaneWidth; ++l) last = std::max(last, k_[l]);
    max_k_ = last;
    if (last < disturbance_at_.size()) return;
    const std::size_t samples = steps_ + 1;
    const std::size_t end = std::min(samples, std::max(last + 1, 2 * disturbance_at_.size() + 256));
    reference_at_.reserve(samples);
    disturbance_at_.reserve(samples);
    for (std::size_t k = disturbance_at_.size(); k < end; ++k) {
      const double t = static_cast<double>(k) * scenario_.dt;
      reference_at_.push_back(scenario_.reference.at(t));
      disturbance_at_.push_back(plant_.disturbance(t));
      uniform_ = uniform_ && same_bits(reference_at_.back(), reference_at_.front()) &&
                 same_bits(disturbance_at_.back(), disturbance_at_.front());
    }
  }

  static bool same_bits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  }
  static bool same_bits(const Reference& a, const Reference& b) {
    return same_bits(a.value, b.value) && same_bits(a.rate, b.rate) &&
           same_bits(a.acceleration, b.acceleration);
  }

  // Starts the queue's next candidates in the idle lanes; false once no lane is active (the
  // queue is empty and every episode ended).
  bool fill(ControllerLanes& controller, LaneQueue& queue) {
    for (std::size_t l = 0; l < kLaneWidth; ++l)
      while (!active_[l] && !drained_) {
        const std::size_t row = queue.take();
        if (row == LaneQueue::kNone) {
          drained_ = true;
          break;
        }
        start(l, row, controller, queue);
      }
    // Lanes never given gains run an accepted candidate's, so that they compute ordinary
    // numbers.
    if (accepted_ != LaneQueue::kNone)
      for (std::size_t l = 0; l < kLaneWidth; ++l)
        if (!has_gains_[l]) {
          controller.set_gains(l, candidates_.row(accepted_));
          has_gains_[l] = true;
        }
    return active_count_ > 0;
  }

  // Candidate `row` begins its episode in lane l, unless the controller refuses its gains.
  void start(std::size_t l, std::size_t row, ControllerLanes& controller, LaneQueue& queue) {
    try {
      controller.set_gains(l, candidates_.row(row));
    } catch (const std::exception& e) {
      queue.write(row, refused(std::string("creating the controller: ") + e.what()));
      wrote_ = true;
      return;
    } catch (...) {
      queue.write(row,
                  refused("creating the controller: an exception that is not a std::exception"));
      wrote_ = true;
      return;
    }
    has_gains_[l] = true;
    if (accepted_ == LaneQueue::kNone) accepted_ = row;
    row_[l] = row;
    k_[l] = 0;
    result_[l] = EpisodeResult{};
    gathered_[l] = false;
    sums_.reset_lane(l);
    s().set_lane(l, initial_);
    active_[l] = true;
    active_bits_[l] = -1;
    k_as_double_[l] = 0.0;
    ++active_count_;
  }

  static EpisodeResult refused(std::string message) {
    EpisodeResult r;
    r.status = EpisodeStatus::failed;
    r.message = std::move(message);
    return r;
  }

  // Active lane l's new state holds the engine's unwritten NaN: the plant's kernel did not write
  // it.
  void check_written(std::size_t l) const {
    for (std::size_t i = 0; i < s().size(); ++i)
      if (unwritten(s()[i][l])) throw LaneKernelFault(problem_.plant_plugin, "step", l);
  }

  bool finite(std::size_t l) const {
    for (std::size_t i = 0; i < s().size(); ++i)
      if (!std::isfinite(s()[i][l])) return false;
    return true;
  }

  // Lane l met end condition `condition` (or left the finite numbers: non_finite first, as in
  // run_episode) at the end of its step k_[l].
  void fall(std::size_t l, std::size_t condition, LaneQueue& queue) {
    EpisodeResult& r = result_[l];
    r.status = finite(l) ? EpisodeStatus::fell : EpisodeStatus::non_finite;
    r.ended_by = condition;
    const double t_end = static_cast<double>(k_[l]) * scenario_.dt;
    if (finite(l)) {
      const double y = s()[at_.tracked][l];
      lane_metrics(l).finish(t_end, scenario_.reference.at(t_end).value - y, y,
                             s()[at_.watched][l]);
    }
    end(l, k_[l], queue);
  }

  // Lane l's scalar accumulator, holding its progress so far (for its last sample and its
  // metrics, once its episode ends).
  MetricsAccumulator& lane_metrics(std::size_t l) {
    if (!gathered_[l]) {
      metrics_.set_progress(sums_.progress(l));
      gathered_[l] = true;
    }
    return metrics_;
  }

  // Lane l's episode ended after `steps` steps: its result as run_episode gives it, and a
  // harmless state until the lane takes another candidate.
  void end(std::size_t l, std::size_t steps, LaneQueue& queue) {
    EpisodeResult& r = result_[l];
    r.steps = steps;
    r.end_time = static_cast<double>(steps) * scenario_.dt;
    r.metrics = lane_metrics(l).metrics();
    detail::fail_if_metrics_not_finite(r);
    active_[l] = false;
    active_bits_[l] = 0;
    --active_count_;
    k_[l] = 0;  // an idle lane reads the tables' first sample (lane_inputs)
    k_as_double_[l] = 0.0;
    s().set_lane(l, plant_.shape().operating_point);
    queue.write(row_[l], std::move(r));
    wrote_ = true;
    row_[l] = LaneQueue::kNone;
  }

  // Episodes of more samples compute them per step (tables of 32 MiB at most).
  static constexpr std::size_t kMaxTabledSamples = std::size_t{1} << 20;
  bool tabled_ = false;
  // Whether every sample of the tables so far is the first one, to the bit (a step reference and
  // a constant disturbance, the usual scenario), and whether the lanes' inputs hold it already.
  bool uniform_ = true;
  bool uniform_written_ = false;

  const EvaluationProblem& problem_;
  const Plant& plant_;
  const Scenario& scenario_;
  const Batch& candidates_;
  const std::size_t steps_;  // the scenario's (Scenario::steps() is not inline: once)
  const detail::StateIndices at_;
  State initial_;
  std::vector<Reference> reference_at_;
  std::vector<double> disturbance_at_;
  // Per lane: its candidate's row, its episode's steps so far and result, whether it runs.
  std::array<std::size_t, kLaneWidth> row_{};
  std::array<std::size_t, kLaneWidth> k_{};
  std::array<EpisodeResult, kLaneWidth> result_{};
  LaneMask active_{};
  LaneBitValues active_bits_{};  // active_ as bits, for the vector selects
  LaneValues k_as_double_{};     // k_ as doubles (exact), for the vector operations
  std::size_t active_count_ = 0;
  // At least the largest k_ of any lane: the tables are extended once it reaches their end.
  std::size_t max_k_ = 0;
  std::array<bool, kLaneWidth> has_gains_{};
  std::size_t accepted_ = LaneQueue::kNone;  // a candidate whose gains the controller took
  bool drained_ = false;
  bool wrote_ = false;
  // The state before and after a step, in turns (no copy of 800 bytes per step).
  std::array<LaneState, 2> states_;
  // One scalar accumulator, which each ending lane's progress passes through in turn (a lane
  // ends within one call of lane_metrics, finish and end), and the sums of every lane.
  MetricsAccumulator metrics_;
  detail::LaneMetrics sums_;
  std::array<bool, kLaneWidth> gathered_{};
  std::size_t current_ = 0;
  std::size_t lane_steps_ = 0;
  LaneValues t_, disturbance_, commanded_, u_;
  LaneReference ref_;
};

// A slice's candidates in one scenario (lane_queue.hpp).
class SliceQueue final : public LaneQueue {
 public:
  SliceQueue(std::size_t begin, std::span<const std::size_t> order, std::atomic<std::size_t>& next,
             std::size_t cases, std::size_t scenario, std::span<EpisodeResult> out)
      : begin_(begin), order_(order), next_(next), cases_(cases), scenario_(scenario), out_(out) {}
  std::size_t take() override {
    const std::size_t i = next_.fetch_add(1, std::memory_order_relaxed);
    return i < order_.size() ? order_[i] : kNone;
  }
  void write(std::size_t row, EpisodeResult&& result) override {
    out_[(row - begin_) * cases_ + scenario_] = std::move(result);
  }

 private:
  std::size_t begin_;
  std::span<const std::size_t> order_;
  std::atomic<std::size_t>& next_;
  std::size_t cases_, scenario_;
  std::span<EpisodeResult> out_;
};

// A queue of exactly one candidate (a candidate run again alone).
class OneCandidate final : public LaneQueue {
 public:
  explicit OneCandidate(std::size_t row) : row_(row) {}
  std::size_t take() override { return std::exchange(row_, kNone); }
  void write(std::size_t /*row*/, EpisodeResult&& result) override { result_ = std::move(result); }
  EpisodeResult result_;

 private:
  std::size_t row_;
};

// The lane interface of scenario case c for `problem`, or nullptrs when a plugin offers none.
struct ScenarioLanes {
  const PlantLanes* plant = nullptr;
  std::unique_ptr<ControllerLanes> controller;
};
ScenarioLanes scenario_lanes(const EvaluationProblem& problem, const ScenarioCase& c) {
  ScenarioLanes lanes{c.plant->lanes(), nullptr};
  if (lanes.plant == nullptr) return lanes;
  lanes.controller =
      problem.controller->create_lanes(detail::controller_setup(problem, c.scenario.dt));
  return lanes;
}

// One candidate alone on the lanes, and on the scalar path if that throws too (a lane plugin
// that throws for it). A candidate's result is so the same whichever candidates shared its lanes.
EpisodeResult run_alone(const EvaluationProblem& problem, const Batch& candidates, std::size_t row,
                        const ScenarioCase& c, std::size_t& lane_steps, bool& on_lanes) {
  try {
    ScenarioLanes lanes = scenario_lanes(problem, c);
    if (lanes.plant != nullptr && lanes.controller) {
      OneCandidate one(row);
      LaneRun run(problem, *c.plant, c.scenario, candidates);
      try {
        run.run(*lanes.plant, *lanes.controller, one);
      } catch (...) {
        lane_steps += run.lane_steps();
        throw;
      }
      lane_steps += run.lane_steps();
      on_lanes = true;
      return std::move(one.result_);
    }
  } catch (const LaneKernelFault&) {
    throw;
  } catch (...) {
  }
  EpisodeResult r = evaluate_episode(problem, candidates.row(row), c);
  lane_steps += r.steps;
  return r;
}

// Every candidate left in `queue` on the scalar path, one evaluate_episode each; adds their steps
// (what they cost) to lane_steps.
void run_scalar(const EvaluationProblem& problem, const Batch& candidates, const ScenarioCase& c,
                LaneQueue& queue, std::size_t& lane_steps) {
  for (std::size_t row = queue.take(); row != LaneQueue::kNone; row = queue.take()) {
    EpisodeResult r = evaluate_episode(problem, candidates.row(row), c);
    lane_steps += r.steps;
    queue.write(row, std::move(r));
  }
}

// Every candidate of `queue` in scenario case c, on the lanes when both plugins offer them, else
// (or for a candidate the lanes threw on, see run_alone) one at a time. Returns true if a result
// came from the lanes; adds what they paid to lane_steps.
bool run_on_lanes(const EvaluationProblem& problem, const Batch& candidates, const ScenarioCase& c,
                  LaneQueue& queue, std::size_t& lane_steps) {
  ScenarioLanes lanes;
  try {
    lanes = scenario_lanes(problem, c);
  } catch (...) {
    lanes = {};  // the scalar path below says what went wrong, candidate by candidate
  }
  bool ran = false;
  while (lanes.plant != nullptr && lanes.controller) {
    std::optional<LaneRun> run;
    try {
      run.emplace(problem, *c.plant, c.scenario, candidates);
    } catch (...) {
      break;  // a scenario the lanes cannot run: every candidate on the scalar path
    }
    try {
      run->run(*lanes.plant, *lanes.controller, queue);
      lane_steps += run->lane_steps();
      return ran || run->wrote();
    } catch (const LaneKernelFault&) {
      throw;  // a kernel that runs but computes garbage: no fallback hides it
    } catch (...) {
      // Which candidate's lane threw is unknown: each one that was running runs again alone,
      // then the rest of the queue on fresh lanes.
      lane_steps += run->lane_steps();
      ran = ran || run->wrote();
      for (std::size_t row : run->in_flight())
        queue.write(row, run_alone(problem, candidates, row, c, lane_steps, ran));
    }
    try {
      lanes = scenario_lanes(problem, c);
    } catch (...) {
      lanes = {};
    }
  }
  run_scalar(problem, candidates, c, queue, lane_steps);
  return ran;
}

// The queue on the lanes where problem.lanes asks for them, else on the scalar path; true if a
// result came from the lanes.
bool run_queue(const EvaluationProblem& problem, const Batch& candidates, const ScenarioCase& c,
               LaneQueue& queue, std::size_t& lane_steps) {
  if (problem.lanes) return run_on_lanes(problem, candidates, c, queue, lane_steps);
  run_scalar(problem, candidates, c, queue, lane_steps);
  return false;
}

}  // namespace

namespace detail {

std::size_t evaluate_queue(const EvaluationProblem& problem, const Batch& candidates,
                           std::size_t begin, std::span<const std::size_t> order,
                           std::atomic<std::size_t>& next, std::size_t scenario,
                           std::span<EpisodeResult> out) {
  SliceQueue queue(begin, order, next, problem.cases.size(), scenario, out);
  std::size_t paid = 0;
  run_queue(problem, candidates, problem.cases[scenario], queue, paid);
  return paid;
}

}  // namespace detail

bool lanes_available(const EvaluationProblem& problem) {
  if (!problem.controller || problem.cases.empty()) return false;
  for (const ScenarioCase& c : problem.cases)
    if (!c.plant || c.plant->lanes() == nullptr) return false;
  try {
    return problem.controller->create_lanes(
               detail::controller_setup(problem, problem.cases.front().scenario.dt)) != nullptr;
  } catch (...) {
    return false;
  }
}

bool evaluate_lane_group(const EvaluationProblem& problem, const Batch& candidates,
                         std::size_t begin, std::size_t end, std::size_t scenario,
                         std::span<EpisodeResult> out, std::size_t* lane_steps) {
  std::vector<std::size_t> order(end > begin ? end - begin : 0);
  std::iota(order.begin(), order.end(), begin);
  std::atomic<std::size_t> next{0};
  SliceQueue queue(begin, order, next, problem.cases.size(), scenario, out);
  std::size_t paid = 0;
  const bool ran = run_queue(problem, candidates, problem.cases[scenario], queue, paid);
  if (lane_steps != nullptr) *lane_steps = paid;
  return ran;
}

}  // namespace tuner
