#include "plugin_boundary.hpp"

#include <algorithm>

#include "plant_parameter_check.hpp"
#include "tuner/controller.hpp"
#include "tuner/error.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/plant.hpp"

namespace tuner::detail {

namespace {

// A plugin's message on the one line the command line prints.
std::string one_line(std::string text) {
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return text;
}

// Called from a catch block: the exception in flight, as the engine's own, naming the plugin.
[[noreturn]] void rethrow_named(const std::string& plugin, const char* entry) {
  const std::string where = plugin + ", " + entry + "(): ";
  try {
    throw;
  } catch (const UsageError& e) {
    throw UsageError(where + one_line(e.what()));
  } catch (const std::exception& e) {
    throw RunError(where + one_line(e.what()));
  } catch (...) {
    throw RunError(where + "an exception that is not a std::exception");
  }
}

template <class Call>
auto guarded(const std::string& plugin, const char* entry, Call&& call) -> decltype(call()) {
  try {
    return call();
  } catch (...) {
    rethrow_named(plugin, entry);
  }
}

template <class T>
std::unique_ptr<T> made(std::unique_ptr<T> object, const std::string& plugin) {
  if (!object) throw RunError(plugin + ", create(): returned nothing");
  return object;
}

class GuardedOptimizer final : public Optimizer {
 public:
  GuardedOptimizer(std::unique_ptr<Optimizer> inner, std::string plugin)
      : inner_(std::move(inner)), plugin_(std::move(plugin)) {}
  const Batch& ask() override {
    return guarded(plugin_, "ask", [&]() -> const Batch& { return inner_->ask(); });
  }
  void tell(std::span<const double> costs) override {
    guarded(plugin_, "tell", [&] { inner_->tell(costs); });
  }
  std::size_t iteration() const override {
    return guarded(plugin_, "iteration", [&] { return inner_->iteration(); });
  }
  std::size_t total_iterations() const override {
    return guarded(plugin_, "total_iterations", [&] { return inner_->total_iterations(); });
  }

 private:
  std::unique_ptr<Optimizer> inner_;
  std::string plugin_;
};

// What every guarded factory shares: the plugin's factory, its name for messages, parameters().
template <class Factory>
class GuardedFactory : public Factory {
 public:
  GuardedFactory(std::shared_ptr<const Factory> inner, std::string plugin)
      : inner_(std::move(inner)), plugin_(std::move(plugin)) {}
  ParameterList parameters() const override {
    return guarded(plugin_, "parameters", [&] { return inner_->parameters(); });
  }

 protected:
  std::shared_ptr<const Factory> inner_;
  std::string plugin_;
};

class GuardedPlantFactory final : public GuardedFactory<PlantFactory> {
 public:
  using GuardedFactory::GuardedFactory;
  // Checked here, once for every caller: a shape the engine cannot simulate (n = 0 or more than
  // kMaxStateDim, an index out of range, a limit or terminal parameter the plant does not have)
  // is refused before anything runs. parameters() is called through its own guard, so that what
  // it throws is named as its own.
  PlantShape shape() const override {
    PlantShape s = guarded(plugin_, "shape", [&] {
      PlantShape shape = inner_->shape();
      validate(shape, "the shape");
      return shape;
    });
    const ParameterList params = parameters();
    guarded(plugin_, "shape", [&] { check_plant_parameters(s, params, "the shape"); });
    return s;
  }
  std::unique_ptr<Plant> create(std::span<const double> values) const override {
    return made(guarded(plugin_, "create", [&] { return inner_->create(values); }), plugin_);
  }
};

class GuardedControllerFactory final : public GuardedFactory<ControllerFactory> {
 public:
  using GuardedFactory::GuardedFactory;
  void check_plant(const PlantShape& shape) const override {
    guarded(plugin_, "check_plant", [&] { inner_->check_plant(shape); });
  }
  ParameterList parameters_for(const PlantShape& shape) const override {
    return guarded(plugin_, "parameters_for", [&] { return inner_->parameters_for(shape); });
  }
  ParameterList parameters_for_model(const Plant& model) const override {
    return guarded(plugin_, "parameters_for_model",
                   [&] { return inner_->parameters_for_model(model); });
  }
  // Once per episode, from the worker threads: whatever it throws or returns is that episode's
  // outcome (evaluate_episode), so it goes to the plugin as it is.
  std::unique_ptr<Controller> create(std::span<const double> gains,
                                     const ControllerSetup& setup) const override {
    return inner_->create(gains, setup);
  }
  // Likewise: whatever it throws sends the group to the scalar path (evaluate_lane_group).
  std::unique_ptr<ControllerLanes> create_lanes(const ControllerSetup& setup) const override {
    return inner_->create_lanes(setup);
  }
  // Like create(): what it throws is the caller's to judge (gains the law refuses have no
  // margins), so it goes to the plugin as it is.
  std::optional<ControllerLinearization> linearization(
      std::span<const double> gains, const ControllerSetup& setup) const override {
    return inner_->linearization(gains, setup);
  }
};

class GuardedOptimizerFactory final : public GuardedFactory<OptimizerFactory> {
 public:
  using GuardedFactory::GuardedFactory;
  std::size_t default_population() const override {
    return guarded(plugin_, "default_population", [&] { return inner_->default_population(); });
  }
  std::size_t default_iterations() const override {
    return guarded(plugin_, "default_iterations", [&] { return inner_->default_iterations(); });
  }
  std::size_t initial_evaluations(std::size_t p) const override {
    return guarded(plugin_, "initial_evaluations", [&] { return inner_->initial_evaluations(p); });
  }
  std::size_t evaluations_per_iteration(std::size_t p) const override {
    return guarded(plugin_, "evaluations_per_iteration",
                   [&] { return inner_->evaluations_per_iteration(p); });
  }
  std::unique_ptr<Optimizer> create(const OptimizerSetup& setup) const override {
    auto optimizer =
        made(guarded(plugin_, "create", [&] { return inner_->create(setup); }), plugin_);
    return std::make_unique<GuardedOptimizer>(std::move(optimizer), plugin_);
  }
};

template <class Typed, class Guarded>
std::shared_ptr<const PluginFactory> typed(const std::shared_ptr<const PluginFactory>& raw,
                                           const PluginInfo& info, const std::string& plugin) {
  auto factory = std::dynamic_pointer_cast<const Typed>(raw);
  if (!factory)
    throw RunError(info.path.string() + ": " + to_string(info.kind) + " plugin '" + info.name +
                   "' made a factory of another kind");
  return std::make_shared<Guarded>(std::move(factory), plugin);
}

}  // namespace

std::shared_ptr<const PluginFactory> guard_factory(std::shared_ptr<const PluginFactory> raw,
                                                   const PluginInfo& info) {
  const std::string plugin = plugin_label(info);
  switch (info.kind) {
    case PluginKind::plant:
      return typed<PlantFactory, GuardedPlantFactory>(raw, info, plugin);
    case PluginKind::controller:
      return typed<ControllerFactory, GuardedControllerFactory>(raw, info, plugin);
    case PluginKind::optimizer:
      return typed<OptimizerFactory, GuardedOptimizerFactory>(raw, info, plugin);
  }
  throw RunError(info.path.string() + ": unknown plugin kind");
}

}  // namespace tuner::detail
