// An optimizer plugin that misbehaves where TUNER_TEST_FAULT says (rogue_fault.hpp). Besides
// throwing from an entry point it can spoil the batch of its second ask() (iteration 1):
//     optimizer.batch.empty   no candidate
//     optimizer.batch.wide    rows one value wider than the box
//     optimizer.batch.narrow  rows one value narrower than the box
//     optimizer.batch.nan     NaN in row 1, column 1
//     optimizer.batch.inf     +infinity in row 1, column 1
//     optimizer.batch.low     row 1, column 1 one below the box's lower bound
//     optimizer.batch.high    row 1, column 1 one above the box's upper bound
// or never finish an iteration (optimizer.stall: iteration() stays 0 whatever it is told), or be
// finished before it starts (optimizer.finished: total_iterations() is 0), or leave the start
// rows out of its first batch (optimizer.warm_start.dropped).
// Working, it evaluates the warm-start rows, then the same population every iteration: the box's
// points (i + 1) / (population + 1) of the way from lower to upper.
#include <limits>

#include "rogue_fault.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/plugin.hpp"

namespace {

class RogueOptimizer final : public tuner::Optimizer {
 public:
  RogueOptimizer(const tuner::OptimizerSetup& setup, rogue::Fault fault)
      : setup_(setup), fault_(std::move(fault)) {}

  const tuner::Batch& ask() override {
    rogue::maybe_throw(fault_, "ask");
    ++asks_;
    const std::size_t n = setup_.population, dim = setup_.box.dim();
    batch_.resize(n, dim);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < dim; ++j) {
        const double share = static_cast<double>(i + 1) / static_cast<double>(n + 1);
        batch_.row(i)[j] =
            setup_.box.lower[j] + share * (setup_.box.upper[j] - setup_.box.lower[j]);
      }
    // TUNER_TEST_FAULT=optimizer.warm_start.dropped: the start rows are not copied in.
    if (asks_ == 1 && fault_.entry != "warm_start")
      for (std::size_t i = 0; i < setup_.initial.size() && i < n; ++i)
        for (std::size_t j = 0; j < dim; ++j) batch_.row(i)[j] = setup_.initial.row(i)[j];
    if (asks_ == 2 && fault_.entry == "batch") spoil(fault_.how);
    return batch_;
  }

  void tell(std::span<const double>) override {
    rogue::maybe_throw(fault_, "tell");
    if (fault_.entry != "stall") ++told_;
  }
  std::size_t iteration() const override {
    rogue::maybe_throw(fault_, "iteration");
    return told_ == 0 ? 0 : told_ - 1;
  }
  std::size_t total_iterations() const override {
    rogue::maybe_throw(fault_, "total_iterations");
    return fault_.entry == "finished" ? 0 : setup_.iterations;
  }

 private:
  void spoil(const std::string& how) {
    const std::size_t n = setup_.population, dim = setup_.box.dim();
    if (how == "empty") batch_.resize(0, dim);
    if (how == "wide") batch_.resize(n, dim + 1);
    if (how == "narrow") batch_.resize(n, dim - 1);
    if (how == "nan") batch_.row(1)[1] = std::numeric_limits<double>::quiet_NaN();
    if (how == "inf") batch_.row(1)[1] = std::numeric_limits<double>::infinity();
    if (how == "low") batch_.row(1)[1] = setup_.box.lower[1] - 1.0;
    if (how == "high") batch_.row(1)[1] = setup_.box.upper[1] + 1.0;
  }

  tuner::OptimizerSetup setup_;
  rogue::Fault fault_;
  tuner::Batch batch_;
  std::size_t asks_ = 0, told_ = 0;
};

class RogueOptimizerFactory final : public tuner::OptimizerFactory {
 public:
  RogueOptimizerFactory() : fault_(rogue::fault_for("optimizer")) {
    rogue::maybe_throw(fault_, "factory");
  }
  tuner::ParameterList parameters() const override {
    rogue::maybe_throw(fault_, "parameters");
    return {};
  }
  std::size_t default_population() const override {
    rogue::maybe_throw(fault_, "default_population");
    return 4;
  }
  std::size_t default_iterations() const override {
    rogue::maybe_throw(fault_, "default_iterations");
    return 3;
  }
  std::size_t initial_evaluations(std::size_t population) const override {
    rogue::maybe_throw(fault_, "initial_evaluations");
    return population;
  }
  std::size_t evaluations_per_iteration(std::size_t population) const override {
    rogue::maybe_throw(fault_, "evaluations_per_iteration");
    return population;
  }
  std::unique_ptr<tuner::Optimizer> create(const tuner::OptimizerSetup& setup) const override {
    rogue::maybe_throw(fault_, "create");
    return std::make_unique<RogueOptimizer>(setup, fault_);
  }

 private:
  rogue::Fault fault_;
};

}  // namespace

TUNER_PLUGIN(tuner::PluginKind::optimizer, "rogue", "1.0.0",
             "misbehaves where TUNER_TEST_FAULT says (plugin-boundary tests)",
             RogueOptimizerFactory)
