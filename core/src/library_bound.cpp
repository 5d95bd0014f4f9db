#include "library_bound.hpp"

#include <exception>

#include "tuner/error.hpp"

namespace tuner::detail {

namespace {

// Calls a plugin factory's create(). An exception it throws is rethrown as a copy made here:
// the original's vtable and message may live in the plugin, which is unloaded when the registry
// goes away, often before the error is printed (a crash in what()). UsageError and RunError keep
// their kind (exit 2 or 3); any other exception becomes a RunError.
template <class Create>
auto created_by_plugin(Create&& create) {
  try {
    return create();
  } catch (const UsageError& e) {
    throw UsageError(std::string(e.what()));
  } catch (const RunError& e) {
    throw RunError(std::string(e.what()));
  } catch (const std::exception& e) {
    throw RunError(std::string(e.what()));
  }
}

// Members are destroyed in reverse order: the object first, then the factory that holds the
// library, so the object's destructor still has its code.
class BoundPlant final : public Plant {
 public:
  BoundPlant(std::shared_ptr<const PlantFactory> owner, std::unique_ptr<Plant> inner)
      : owner_(std::move(owner)), inner_(std::move(inner)) {}
  State derivative(const State& s, const PlantInput& in) const override {
    return inner_->derivative(s, in);
  }
  double disturbance(double t) const override { return inner_->disturbance(t); }
  double limit_voltage(double v) const override { return inner_->limit_voltage(v); }
  AffineModel affine(const State& s, double force) const override {
    return inner_->affine(s, force);
  }
  State step(const State& s, const PlantInput& in, double dt) const override {
    return inner_->step(s, in, dt);
  }

 private:
  std::shared_ptr<const PlantFactory> owner_;
  std::unique_ptr<Plant> inner_;
};

class BoundController final : public Controller {
 public:
  BoundController(std::shared_ptr<const ControllerFactory> owner,
                  std::unique_ptr<Controller> inner)
      : owner_(std::move(owner)), inner_(std::move(inner)) {}
  double update(double t, const State& s, const Reference& ref) override {
    return inner_->update(t, s, ref);
  }

 private:
  std::shared_ptr<const ControllerFactory> owner_;
  std::unique_ptr<Controller> inner_;
};

class BoundOptimizer final : public Optimizer {
 public:
  BoundOptimizer(std::shared_ptr<const OptimizerFactory> owner, std::unique_ptr<Optimizer> inner)
      : owner_(std::move(owner)), inner_(std::move(inner)) {}
  const Batch& ask() override { return inner_->ask(); }
  void tell(std::span<const double> costs) override { inner_->tell(costs); }
  std::size_t iteration() const override { return inner_->iteration(); }
  std::size_t total_iterations() const override { return inner_->total_iterations(); }

 private:
  std::shared_ptr<const OptimizerFactory> owner_;
  std::unique_ptr<Optimizer> inner_;
};

class BoundPlantFactory final : public PlantFactory {
 public:
  explicit BoundPlantFactory(std::shared_ptr<const PlantFactory> inner)
      : inner_(std::move(inner)) {}
  ParameterList parameters() const override { return inner_->parameters(); }
  std::unique_ptr<Plant> create(std::span<const double> values) const override {
    auto made = created_by_plugin([&] { return inner_->create(values); });
    if (!made) return nullptr;
    return std::make_unique<BoundPlant>(inner_, std::move(made));
  }

 private:
  std::shared_ptr<const PlantFactory> inner_;
};

class BoundControllerFactory final : public ControllerFactory {
 public:
  explicit BoundControllerFactory(std::shared_ptr<const ControllerFactory> inner)
      : inner_(std::move(inner)) {}
  ParameterList parameters() const override { return inner_->parameters(); }
  std::unique_ptr<Controller> create(std::span<const double> gains,
                                     const ControllerSetup& setup) const override {
    auto made = created_by_plugin([&] { return inner_->create(gains, setup); });
    if (!made) return nullptr;
    return std::make_unique<BoundController>(inner_, std::move(made));
  }

 private:
  std::shared_ptr<const ControllerFactory> inner_;
};

class BoundOptimizerFactory final : public OptimizerFactory {
 public:
  explicit BoundOptimizerFactory(std::shared_ptr<const OptimizerFactory> inner)
      : inner_(std::move(inner)) {}
  ParameterList parameters() const override { return inner_->parameters(); }
  std::size_t default_population() const override { return inner_->default_population(); }
  std::size_t default_iterations() const override { return inner_->default_iterations(); }
  std::size_t initial_evaluations(std::size_t p) const override {
    return inner_->initial_evaluations(p);
  }
  std::size_t evaluations_per_iteration(std::size_t p) const override {
    return inner_->evaluations_per_iteration(p);
  }
  std::unique_ptr<Optimizer> create(const OptimizerSetup& setup) const override {
    auto made = created_by_plugin([&] { return inner_->create(setup); });
    if (!made) return nullptr;
    return std::make_unique<BoundOptimizer>(inner_, std::move(made));
  }

 private:
  std::shared_ptr<const OptimizerFactory> inner_;
};

}  // namespace

std::shared_ptr<const PlantFactory> bind_library(std::shared_ptr<const PlantFactory> inner) {
  return std::make_shared<BoundPlantFactory>(std::move(inner));
}
std::shared_ptr<const ControllerFactory> bind_library(
    std::shared_ptr<const ControllerFactory> inner) {
  return std::make_shared<BoundControllerFactory>(std::move(inner));
}
std::shared_ptr<const OptimizerFactory> bind_library(
    std::shared_ptr<const OptimizerFactory> inner) {
  return std::make_shared<BoundOptimizerFactory>(std::move(inner));
}

}  // namespace tuner::detail
