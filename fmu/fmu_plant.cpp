#include "fmu_plant.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <mutex>
#include <vector>

#include "fmu_instance.hpp"
#include "shape_card.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::fmu {

namespace {

constexpr double kHuge = 1e300;

// What the card adds to the FMU's description, resolved to its variables.
struct FmuModel {
  std::shared_ptr<const UnpackedFmu> fmu;
  PlantShape shape;
  ParameterList parameters;                          // the FMU's, then the card's (shape_card.hpp)
  std::vector<fmi2::ValueReference> parameter_refs;  // of the FMU's parameters, in order
  std::vector<fmi2::ValueReference> state_refs;      // of the state variables
  fmi2::ValueReference input_ref = 0;
  std::optional<std::vector<double>> card_a, card_b;  // a card's linearization (row major A)
};

std::string names_of(const std::vector<const RealVariable*>& vars) {
  std::string out;
  for (const RealVariable* v : vars) out += (out.empty() ? "" : ", ") + v->name;
  return out.empty() ? "none" : out;
}

const RealVariable& named_variable(const ModelDescription& d, const nlohmann::json& card,
                                   const char* key, const std::string& where) {
  if (!card[key].is_string()) throw UsageError(where + ": " + key + " is not a variable name");
  const std::string name = card[key].get<std::string>();
  const RealVariable* v = d.find(name);
  if (v == nullptr)
    throw UsageError(where + ": " + key + " '" + name + "' is no Real variable of the FMU");
  return *v;
}

// A row-major matrix of rows x cols finite numbers at card[key].
std::vector<double> matrix(const nlohmann::json& j, std::size_t rows, std::size_t cols,
                           const std::string& where) {
  const auto bad = [&] {
    return UsageError(where + " must be " + std::to_string(rows) + " x " + std::to_string(cols) +
                      " finite numbers");
  };
  if (!j.is_array() || j.size() != rows) throw bad();
  std::vector<double> out;
  for (const auto& row : j) {
    const nlohmann::json r = cols == 1 && row.is_number() ? nlohmann::json::array({row}) : row;
    if (!r.is_array() || r.size() != cols) throw bad();
    for (const auto& x : r) {
      if (!x.is_number() || !std::isfinite(x.get<double>())) throw bad();
      out.push_back(x.get<double>());
    }
  }
  return out;
}

FmuModel resolve(std::shared_ptr<const UnpackedFmu> fmu, const nlohmann::json& card,
                 const std::string& card_where, bool has_card) {
  FmuModel m;
  const ModelDescription& d = fmu->description();
  const std::string where = fmu->where();
  const bool me = fmu->type() == fmi2::kModelExchange;

  // States: Model Exchange's continuous states (what ModelStructure/Derivatives differentiate);
  // a Co-Simulation FMU's from the card, else from its Derivatives if it lists them.
  std::vector<const RealVariable*> states;
  if (!me && card.contains("states")) {
    if (!card["states"].is_array()) throw UsageError(card_where + ": states is not a list");
    for (std::size_t i = 0; i < card["states"].size(); ++i) {
      nlohmann::json one{{"s", card["states"][i]}};
      states.push_back(
          &named_variable(d, one, "s", card_where + ": states[" + std::to_string(i) + "]"));
    }
  } else {
    for (std::size_t i : d.derivatives) {
      const RealVariable& der = d.variables[i];
      if (!der.derivative_of)
        throw UsageError(where + ": modelDescription.xml: derivative '" + der.name +
                         "' names no state (no derivative attribute)");
      states.push_back(&d.variables[*der.derivative_of]);
    }
  }
  if (states.empty())
    throw UsageError(where + (me ? ": has no continuous states"
                                 : ": names no states; list them in its card (states)"));
  if (states.size() > kMaxStateDim)
    throw UsageError(where + ": has " + std::to_string(states.size()) + " states, more than " +
                     std::to_string(kMaxStateDim));
  std::vector<Quantity> quantities;
  for (const RealVariable* v : states) {
    quantities.push_back({v->name, v->unit, v->description});
    m.state_refs.push_back(v->reference);
  }

  std::vector<const RealVariable*> inputs, outputs;
  for (const RealVariable& v : d.variables) {
    if (v.causality == "input") inputs.push_back(&v);
    if (v.causality == "output") outputs.push_back(&v);
  }
  if (!d.outputs.empty()) {
    outputs.clear();
    for (std::size_t i : d.outputs) outputs.push_back(&d.variables[i]);
  }
  const RealVariable* input = nullptr;
  if (card.contains("input")) {
    input = &named_variable(d, card, "input", card_where);
    if (input->causality != "input")
      throw UsageError(card_where + ": input '" + input->name + "' has causality \"" +
                       input->causality + "\", not \"input\"");
  } else if (inputs.size() == 1) {
    input = inputs.front();
  } else {
    throw UsageError(where + (inputs.empty() ? ": has no real input to drive"
                                             : ": has several real inputs (" + names_of(inputs) +
                                                   "); name one in its card (input)"));
  }
  m.input_ref = input->reference;

  // The tracked state: the card's (a state, or an output that is one: the same value reference),
  // else the first output's.
  const RealVariable* tracked = nullptr;
  if (card.contains("tracked"))
    tracked = &named_variable(d, card, "tracked", card_where);
  else if (!outputs.empty())
    tracked = outputs.front();
  std::size_t tracked_index = 0;
  if (tracked) {
    const auto it = std::find(m.state_refs.begin(), m.state_refs.end(), tracked->reference);
    if (it == m.state_refs.end())
      throw UsageError((card.contains("tracked") ? card_where + ": tracked" : where + ": output") +
                       " '" + tracked->name +
                       "' is not a state; the engine tracks a state (name one in the card)");
    tracked_index = static_cast<std::size_t>(it - m.state_refs.begin());
  }
  if (!has_card)
    std::cerr << "tuner: note: " << where << " has no card: input '" << input->name
              << "', tracked '" << quantities[tracked_index].name << "' (docs/fmu.md)\n";

  for (const RealVariable& v : d.variables) {
    if (v.causality != "parameter" || (v.variability != "fixed" && v.variability != "tunable"))
      continue;
    const double start = v.start.value_or(0.0);
    m.parameters.push_back({v.name, start, v.min.value_or(-kHuge), v.max.value_or(kHuge), v.unit,
                            v.description.empty() ? "FMU parameter" : v.description});
    m.parameter_refs.push_back(v.reference);
  }
  MappedShape mapped =
      map_card_to_shape(std::move(quantities), {input->name, input->unit, input->description},
                        tracked_index, read_shape_card(card, card_where), card_where);
  for (const ParameterSpec& p : mapped.parameters) {
    if (find_parameter(m.parameters, p.name))
      throw UsageError(where + ": has a parameter named '" + p.name +
                       "', which the engine's card keys use");
    m.parameters.push_back(p);
  }
  m.shape = std::move(mapped.shape);

  if (card.contains("linearization")) {
    const std::string at = card_where + ": linearization";
    refuse_unknown_keys(card["linearization"], {"A", "B"}, at);
    const std::size_t n = m.shape.size();
    m.card_a = matrix(card["linearization"].value("A", nlohmann::json()), n, n, at + ".A");
    m.card_b = matrix(card["linearization"].value("B", nlohmann::json()), n, 1, at + ".B");
  }
  m.fmu = std::move(fmu);
  return m;
}

// The values the engine sets before initialization: the FMU's parameters and, for
// Co-Simulation, the initial state.
struct Settings {
  std::vector<fmi2::ValueReference> refs;
  std::vector<double> values;
};

class FmuPlantBase : public Plant {
 public:
  FmuPlantBase(std::shared_ptr<const FmuModel> model, std::span<const double> values)
      : model_(std::move(model)) {
    const std::size_t fmu_params = model_->parameter_refs.size();
    params_.refs = model_->parameter_refs;
    params_.values.assign(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(fmu_params));
    input_limit_ = values[fmu_params];  // input_limit, the first of the card's
  }
  const PlantShape& shape() const override { return model_->shape; }
  double disturbance(double) const override { return 0.0; }
  double limit_input(double commanded) const override {
    return input_limit_ > 0.0 ? std::clamp(commanded, -input_limit_, input_limit_) : commanded;
  }
  bool linearization(const State&, double, std::span<double> A,
                     std::span<double> B) const override {
    if (!model_->card_a) return false;
    std::copy(model_->card_a->begin(), model_->card_a->end(), A.begin());
    std::copy(model_->card_b->begin(), model_->card_b->end(), B.begin());
    return true;
  }

 protected:
  std::shared_ptr<const FmuModel> model_;
  Settings params_;
  double input_limit_ = 0.0;
};

// Model Exchange: one episode integrates its own instance with RK4, handling events after each
// step (section 3.2.2: fmi2CompletedIntegratorStep, a state event as a sign change of an event
// indicator, a time event reached): the event is handled at the end of the step that reaches
// it, which the fixed-step integration cannot locate more finely.
class MeEpisode final : public PlantEpisode {
 public:
  MeEpisode(std::shared_ptr<const FmuModel> model, const Settings& params, const State& initial,
            fmi2::ValueReference input)
      : instance_(model->fmu, params.refs, params.values),
        input_(input),
        n_(initial.size()),
        indicators_(model->fmu->description().event_indicators),
        next_indicators_(indicators_.size()) {
    instance_.set_states({initial.data(), n_});
    if (!indicators_.empty()) instance_.get_event_indicators(indicators_);
  }

  State step(const State& s, const PlantInput& in, double t, double dt) override {
    instance_.set_real({&input_, 1}, {&in.u, 1});
    // rk4_step evaluates its stages in order: at t, t + dt/2, t + dt/2 and t + dt.
    const double stage_time[4] = {t, t + 0.5 * dt, t + 0.5 * dt, t + dt};
    int stage = 0;
    State next = rk4_step(
        [&](const State& x, const PlantInput&) {
          instance_.set_time(stage_time[stage++ & 3]);
          instance_.set_states({x.data(), n_});
          State dx(n_);
          instance_.get_derivatives({dx.data(), n_});
          return dx;
        },
        s, in, dt);
    const double t_end = t + dt;
    instance_.set_time(t_end);
    instance_.set_states({next.data(), n_});
    bool event = instance_.completed_integrator_step(t_end);
    if (!indicators_.empty()) {
      instance_.get_event_indicators(next_indicators_);
      for (std::size_t i = 0; i < indicators_.size(); ++i)
        event |= (indicators_[i] > 0.0) != (next_indicators_[i] > 0.0);
    }
    // A time event within a relative rounding of the step's end belongs to this step.
    if (const auto te = instance_.next_event_time())
      event |= *te <= t_end + 1e-12 * std::max(1.0, std::abs(t_end));
    if (event) {
      if (instance_.handle_event(t_end)) instance_.get_states({next.data(), n_});
      if (!indicators_.empty()) instance_.get_event_indicators(next_indicators_);
    }
    indicators_.swap(next_indicators_);
    return next;
  }

 private:
  Instance instance_;
  fmi2::ValueReference input_;
  std::size_t n_;
  std::vector<double> indicators_, next_indicators_;
};

class MePlant final : public FmuPlantBase {
 public:
  using FmuPlantBase::FmuPlantBase;

  // From instances kept for the purpose: a Plant is shared by threads, an instance is not.
  State derivative(const State& s, const PlantInput& in) const override {
    std::unique_ptr<Instance> instance = take();
    const std::size_t n = s.size();
    instance->set_time(0.0);
    instance->set_real({&model_->input_ref, 1}, {&in.u, 1});
    instance->set_states({s.data(), n});
    State dx(n);
    instance->get_derivatives({dx.data(), n});
    give_back(std::move(instance));
    return dx;
  }

  std::unique_ptr<PlantEpisode> start_episode(const State& initial) const override {
    return std::make_unique<MeEpisode>(model_, params_, initial, model_->input_ref);
  }

 private:
  std::unique_ptr<Instance> take() const {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!spare_.empty()) {
        std::unique_ptr<Instance> i = std::move(spare_.back());
        spare_.pop_back();
        return i;
      }
    }
    return std::make_unique<Instance>(model_->fmu, params_.refs, params_.values);
  }
  void give_back(std::unique_ptr<Instance> i) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    spare_.push_back(std::move(i));
  }
  // The spare instances for derivative(): guarded, so concurrent calls each get their own.
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<Instance>> spare_;
};

// Co-Simulation: the initial state is set before initialization (the state variables' start
// values), then one fmi2DoStep per control step, the state read back after it.
class CsEpisode final : public PlantEpisode {
 public:
  // `settings`: the parameters and the state variables with their initial values.
  CsEpisode(std::shared_ptr<const FmuModel> model, const Settings& settings)
      : model_(std::move(model)), instance_(model_->fmu, settings.refs, settings.values) {}

  State step(const State& s, const PlantInput& in, double t, double dt) override {
    instance_.set_real({&model_->input_ref, 1}, {&in.u, 1});
    instance_.do_step(t, dt);
    State next(s.size());
    instance_.get_real(model_->state_refs, {next.data(), s.size()});
    return next;
  }

 private:
  std::shared_ptr<const FmuModel> model_;
  Instance instance_;
};

class CsPlant final : public FmuPlantBase {
 public:
  using FmuPlantBase::FmuPlantBase;
  State derivative(const State&, const PlantInput&) const override {
    throw UsageError(model_->fmu->where() +
                     ": is a Co-Simulation FMU, which has no derivatives to linearize; give "
                     "its card a linearization (A, B) or export it for Model Exchange");
  }
  State step(const State&, const PlantInput&, double) const override {
    throw RunError(model_->fmu->where() + ": a Co-Simulation FMU steps only in an episode");
  }
  std::unique_ptr<PlantEpisode> start_episode(const State& initial) const override {
    Settings settings = params_;
    settings.refs.insert(settings.refs.end(), model_->state_refs.begin(), model_->state_refs.end());
    settings.values.insert(settings.values.end(), initial.begin(), initial.end());
    return std::make_unique<CsEpisode>(model_, settings);
  }
};

class FmuFactory final : public PlantFactory {
 public:
  explicit FmuFactory(std::shared_ptr<const FmuModel> model) : model_(std::move(model)) {}
  ParameterList parameters() const override { return model_->parameters; }
  PlantShape shape() const override { return model_->shape; }
  std::unique_ptr<Plant> create(std::span<const double> values) const override {
    check_values(model_->parameters, values, model_->fmu->where());
    if (model_->fmu->type() == fmi2::kModelExchange)
      return std::make_unique<MePlant>(model_, values);
    return std::make_unique<CsPlant>(model_, values);
  }

 private:
  std::shared_ptr<const FmuModel> model_;
};

}  // namespace

std::shared_ptr<const PlantFactory> fmu_plant_factory(
    const std::filesystem::path& fmu, const std::optional<std::filesystem::path>& card_path) {
  std::filesystem::path card_file = card_path.value_or(fmu.string() + ".json");
  std::error_code ec;
  const bool has_card = card_path || std::filesystem::exists(card_file, ec);
  nlohmann::json card = nlohmann::json::object();
  const std::string card_where = "plant card '" + card_file.string() + "'";
  if (has_card) {
    card = read_json_file(card_file, "plant card");
    refuse_unknown_keys(card,
                        {"interface", "input", "tracked", "states", "linearization", "input_limit",
                         "terminal_windows", "operating_point", "step", "default_step"},
                        card_where);
  }
  std::optional<fmi2::Type> type;
  if (card.contains("interface")) {
    const std::string i = card["interface"].is_string() ? card["interface"].get<std::string>() : "";
    if (i != "model_exchange" && i != "co_simulation")
      throw UsageError(card_where + ": interface = " + card["interface"].dump() +
                       " is neither \"model_exchange\" nor \"co_simulation\"");
    type = i == "model_exchange" ? fmi2::kModelExchange : fmi2::kCoSimulation;
  }
  auto model = std::make_shared<const FmuModel>(
      resolve(UnpackedFmu::open(fmu, type), card, card_where, has_card));
  return std::make_shared<FmuFactory>(std::move(model));
}

}  // namespace tuner::fmu
