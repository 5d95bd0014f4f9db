#include "bench_support.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tuner/constraint.hpp"
#include "tuner/scenario.hpp"

namespace tuner::bench {

SuiteSettings& settings() {
  static SuiteSettings s;
  return s;
}

const PluginRegistry& registry() {
  static const PluginRegistry r(PluginRegistry::default_folders({}));
  return r;
}

bool has_controller(const std::string& name) {
  const auto names = registry().names(PluginKind::controller);
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool skip_unless_built(benchmark::State& state, const std::string& controller) {
  if (has_controller(controller)) return false;
  state.SkipWithError(("controller plugin '" + controller + "' is not built").c_str());
  return true;
}

benchmark::internal::Benchmark* run_once(benchmark::internal::Benchmark* b) {
  return b->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
}

StepProblem make_step_problem(const std::string& controller) {
  return make_step_problem(TunedProblem{controller, controller, false});
}

const std::vector<TunedProblem>& tuned_problems() {
  static const std::vector<TunedProblem> problems = [] {
    std::vector<TunedProblem> out;
    for (const std::string& c : tuned_controllers()) out.push_back({c, c, false});
    for (const std::string& c : tuned_controllers()) out.push_back({c + "_24V", c, true});
    return out;
  }();
  return problems;
}

StepProblem make_step_problem(const TunedProblem& tuned) {
  app::ProblemSpec spec;
  spec.plant = "twsb";
  spec.controller = tuned.controller;
  spec.scenarios = {"step"};
  if (tuned.buildable) {
    const std::string where = "the buildable problem (bench_support.cpp)";
    spec.settings.push_back({"Vmax", 24.0, where});
    for (const char* text : {"max_abs_theta<=0.3", "max_abs_u_commanded<=24"})
      spec.objective.constraints.push_back(parse_constraint(text, where, ""));
  }
  StepProblem out;
  out.problem = app::build_problem(registry(), spec);
  const ParameterList params = out.problem.controller_parameters;
  out.layout = std::make_unique<app::GainLayout>(params, std::vector<app::BoundSetting>{},
                                                 std::vector<app::FixSetting>{});
  // Candidates are in search coordinates (log10 for a log-scale gain): map them back per episode.
  out.description = app::describe(out.problem, out.layout->map());
  out.problem.evaluation = build_evaluation_problem(registry(), out.description);
  out.default_gains.resize(params.size());
  out.layout->space().to_search(default_values(params), out.default_gains);
  return out;
}

Batch swarm_near(const std::vector<double>& gains, std::size_t size) {
  Batch batch(size, gains.size());
  for (std::size_t i = 0; i < size; ++i)
    for (std::size_t j = 0; j < gains.size(); ++j) {
      const double spread = 0.02 * (static_cast<double>((i * 7 + j * 3) % 11) / 5.0 - 1.0);
      batch.row(i)[j] = gains[j] * (1.0 + spread);
    }
  return batch;
}

const std::vector<std::string>& throughput_controllers() {
  static const std::vector<std::string> names{"state-feedback", "lqr", "ismc", "mismc"};
  return names;
}

const std::vector<std::string>& tuned_controllers() {
  static const std::vector<std::string> names{"ismc", "mismc"};
  return names;
}

const std::vector<std::string>& our_optimizers() {
  static const std::vector<std::string> names{"mpso", "mcs", "pso", "cs", "cmaes", "de", "random"};
  return names;
}

std::size_t iterations_for_budget(std::size_t budget, std::size_t initial,
                                  std::size_t per_iteration) {
  return budget > initial + per_iteration ? (budget - initial) / per_iteration : 1;
}

TuningBudget convergence_budget() {
  TuningBudget budget;
  budget.max_evaluations = settings().max_evaluations;
  return budget;
}

const std::vector<OptimizerConfig>& convergence_optimizers() {
  // Our cmaes also at pagmo2's settings (population 30, sigma0 half the box width, from the best
  // of a uniform first generation) with its IPOP restarts, and jDE as pagmo2's sade runs it:
  // exponential crossover, a component past a bound redrawn in the box, each member's F and CR
  // drawn at the start (docs/tuning.md part c, why ours lost).
  static const std::vector<OptimizerConfig> configs = [] {
    std::vector<OptimizerConfig> out;
    for (const std::string& name : our_optimizers()) out.push_back({name, name, 0, {}});
    out.push_back({"cmaes_p30", "cmaes", 30, {{"sigma0", 0.5}, {"start", 1}}});
    // And as one run, without restarts, as pagmo2's cmaes: on the buildable problems a run
    // climbs for thousands of evaluations out of the infeasible band, and `stall` restarts it
    // on the way (docs/tuning.md part c).
    out.push_back(
        {"cmaes_p30_1run", "cmaes", 30, {{"sigma0", 0.5}, {"start", 1}, {"restarts", 0}}});
    // One run with the active covariance update at population 50: the negative weights push C
    // away from the fallen and infeasible samples, and the run climbs out of the infeasible
    // band and converges within the budget (docs/tuning.md part c).
    out.push_back({"cmaes_p50_active",
                   "cmaes",
                   50,
                   {{"sigma0", 0.5}, {"start", 1}, {"restarts", 0}, {"active", 1}}});
    out.push_back({"jde", "de", 20, {{"variant", 2}, {"crossover", 1}, {"bounds", 1}}});
    // jde with JADE's current-to-pbest/1 mutation and archive (docs/optimizers.md, DE).
    out.push_back(
        {"jde_pb", "de", 20, {{"variant", 2}, {"crossover", 1}, {"bounds", 1}, {"mutation", 1}}});
    return out;
  }();
  return configs;
}

std::unique_ptr<Optimizer> make_optimizer(const std::string& name, const Box& box,
                                          std::uint64_t seed) {
  return make_optimizer(OptimizerConfig{name, name, 0, {}}, box, seed);
}

std::unique_ptr<Optimizer> make_optimizer(const OptimizerConfig& config, const Box& box,
                                          std::uint64_t seed) {
  const auto factory = registry().optimizer(config.optimizer);
  OptimizerSetup setup;
  setup.box = box;
  setup.population = config.population > 0 ? config.population : factory->default_population();
  if (settings().iterations > 0)
    setup.iterations = settings().iterations;
  else if (settings().max_evaluations > 0)
    setup.iterations = iterations_for_budget(settings().max_evaluations,
                                             factory->initial_evaluations(setup.population),
                                             factory->evaluations_per_iteration(setup.population));
  else
    setup.iterations = factory->default_iterations();
  setup.seed = seed;
  const ParameterList options = factory->parameters();
  setup.options = default_values(options);
  for (const auto& [name, value] : config.options) {
    const auto at = std::ranges::find(options, name, &ParameterSpec::name);
    if (at == options.end())
      throw std::invalid_argument(config.optimizer + " has no option '" + name + "'");
    setup.options[static_cast<std::size_t>(at - options.begin())] = value;
  }
  return factory->create(setup);
}

const std::vector<double>& cost_targets(const std::string& controller) {
  // The cost (position ISE on the 1 m step, m^2 s; the defaults score 0.73 for ISMC, 0.82 for
  // MISMC), targets read off a 10-seed run of every optimizer, ours and pagmo2's, at the paper's
  // budget (docs/benchmarks.md): 2 is reached by most runs, 1 by about half the runs of the better
  // optimizers, 0.8 by few (most of pso's on ISMC). Tighter ones (0.6) were reached by none.
  // With a budget of 5,000 evaluations or more (--tuner_max_evaluations), the targets go down to
  // 0.5: 0.556 is issue 12's goal for the best step ISE, and the best single runs on the default
  // boxes reach 0.46-0.54 in 10,000 evaluations (docs/tuning.md, part a).
  static const std::vector<double> targets{2.0, 1.0, 0.8};
  static const std::vector<double> long_targets{1.0, 0.7, 0.6, 0.556, 0.5};
  static const std::vector<double> none;
  const auto& tuned = tuned_controllers();
  if (std::find(tuned.begin(), tuned.end(), controller) == tuned.end()) return none;
  return settings().max_evaluations >= 5000 ? long_targets : targets;
}

const std::vector<double>& cost_targets(const TunedProblem& tuned) {
  // The buildable step's ISE: about 2.8 after 3000 evaluations of cmaes on ismc.
  static const std::vector<double> buildable{5.0, 4.0, 3.0, 2.8, 2.6};
  static const std::vector<double> none;
  if (!tuned.buildable) return cost_targets(tuned.controller);
  return settings().max_evaluations >= 5000 ? buildable : none;
}

double process_cpu_s() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

const CurvePoint* first_reaching(const Curve& curve, double target) {
  for (const CurvePoint& p : curve)
    if (p.best_cost <= target) return &p;
  return nullptr;
}

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

namespace {
// Google Benchmark's JSON has no infinity: "the median seed never got there" is written as -1.
double finite_or_minus_one(double v) { return std::isfinite(v) ? v : -1.0; }

std::string target_label(double target) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", target);
  return text;
}
}  // namespace

namespace {
// Busy time of all CPUs since boot, s: every /proc/stat field except idle and iowait; 0 where
// there is no /proc/stat.
double machine_busy_s() {
  std::ifstream in("/proc/stat");
  std::string cpu;
  double total = 0.0, field = 0.0;
  in >> cpu;
  for (int i = 0; i < 8 && in >> field; ++i)
    if (i != 3 && i != 4) total += field;  // 3: idle, 4: iowait
  return total / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double clock_s(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

OtherLoad::OtherLoad()
    : busy_s_(machine_busy_s()),
      own_s_(clock_s(CLOCK_PROCESS_CPUTIME_ID)),
      wall_s_(clock_s(CLOCK_MONOTONIC)) {}

double OtherLoad::cores() const {
  const double wall = clock_s(CLOCK_MONOTONIC) - wall_s_;
  const double others = (machine_busy_s() - busy_s_) - (clock_s(CLOCK_PROCESS_CPUTIME_ID) - own_s_);
  return wall > 0.0 ? std::max(0.0, others / wall) : 0.0;
}

void report_pairs(benchmark::State& state, const std::vector<double>& a_s,
                  const std::vector<double>& b_s, const std::string& a_name,
                  const std::string& b_name, const std::string& ratio_name) {
  std::vector<double> ratios;
  for (std::size_t i = 0; i < a_s.size() && i < b_s.size(); ++i) ratios.push_back(a_s[i] / b_s[i]);
  state.counters[a_name + "_ms"] = 1e3 * median(a_s);
  state.counters[b_name + "_ms"] = 1e3 * median(b_s);
  state.counters[ratio_name] = median(ratios);
  state.counters["pairs"] = static_cast<double>(ratios.size());
}

void report_convergence(benchmark::State& state, const std::vector<Curve>& curves,
                        const std::vector<double>& targets, double total_wall_s,
                        std::size_t total_steps) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  std::vector<double> finals;
  double evaluations = 0.0, cpu_s = 0.0;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    if (curves[k].empty()) continue;
    finals.push_back(curves[k].back().best_cost);
    evaluations += static_cast<double>(curves[k].back().evaluations);
    cpu_s += curves[k].back().cpu_s;
    state.counters["final_cost@seed" + std::to_string(k + 1)] = curves[k].back().best_cost;
  }
  state.counters["seeds"] = static_cast<double>(curves.size());
  state.counters["final_cost_median"] = median(finals);
  state.counters["final_cost_best"] =
      finals.empty() ? 0.0 : *std::min_element(finals.begin(), finals.end());
  state.counters["final_cost_worst"] =
      finals.empty() ? 0.0 : *std::max_element(finals.begin(), finals.end());
  state.counters["evaluations_per_run"] = curves.empty() ? 0.0 : evaluations / curves.size();
  state.counters["wall_s_per_evaluation"] = evaluations > 0 ? total_wall_s / evaluations : 0.0;
  state.counters["cpu_s_per_evaluation"] = evaluations > 0 ? cpu_s / evaluations : 0.0;
  // Evaluations end early when a candidate falls, and optimizers differ in how many of theirs
  // fall: wall time per integration step compares the evaluators' speed despite that.
  state.counters["wall_ns_per_step"] =
      total_steps > 0 ? 1e9 * total_wall_s / static_cast<double>(total_steps) : 0.0;
  state.counters["steps_per_evaluation"] =
      evaluations > 0 ? static_cast<double>(total_steps) / evaluations : 0.0;
  for (double target : targets) {
    std::vector<double> evals, walls, cpus;
    double reached = 0;
    for (const Curve& c : curves) {
      const CurvePoint* p = first_reaching(c, target);
      evals.push_back(p ? static_cast<double>(p->evaluations) : kNever);
      walls.push_back(p ? p->wall_s : kNever);
      cpus.push_back(p ? p->cpu_s : kNever);
      if (p) ++reached;
    }
    const std::string t = target_label(target);
    state.counters["reached@" + t] = reached;
    state.counters["evals_to@" + t] = finite_or_minus_one(median(evals));
    state.counters["wall_s_to@" + t] = finite_or_minus_one(median(walls));
    state.counters["cpu_s_to@" + t] = finite_or_minus_one(median(cpus));
  }
}

}  // namespace tuner::bench
