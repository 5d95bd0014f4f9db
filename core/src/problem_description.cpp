#include "tuner/problem_description.hpp"

#include <cmath>
#include <limits>

#include "tuner/error.hpp"

namespace tuner {

using nlohmann::json;

namespace {

// ---- JSON out: every double exact (finite ones as numbers, the others as strings) ----

json number(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

json numbers(std::span<const double> values) {
  json out = json::array();
  for (double v : values) out.push_back(number(v));
  return out;
}

json scenario_json(const Scenario& s) {
  const ReferenceProfile& r = s.reference;
  json overrides = json::array();
  for (const auto& [name, value] : s.plant_overrides) overrides.push_back({name, number(value)});
  json bounds = json::array();
  for (const TerminalBound& b : s.terminal_bounds)
    bounds.push_back({b.state, number(b.lower), number(b.upper), b.condition});
  return {{"name", s.name},
          {"source", s.source},
          {"reference",
           {{"kind", r.kind == ReferenceProfile::Kind::sine ? "sine" : "step"},
            {"amplitude", number(r.amplitude)},
            {"omega", number(r.omega)},
            {"phase", number(r.phase)},
            {"offset", number(r.offset)},
            {"start", number(r.start)}}},
          {"plant_overrides", overrides},
          {"duration", number(s.duration)},
          {"dt", number(s.dt)},
          {"initial", numbers({s.initial.begin(), s.initial.end()})},
          {"terminal_limit", number(s.terminal_limit)},
          {"terminal_bounds", bounds}};
}

json gains_json(const FreeGainLayout& g) {
  json parameters = json::array();
  for (const ParameterSpec& p : g.parameters)
    parameters.push_back({{"name", p.name},
                          {"default", number(p.default_value)},
                          {"lower", number(p.lower)},
                          {"upper", number(p.upper)},
                          {"unit", p.unit},
                          {"description", p.description},
                          {"scale", to_string(p.scale)}});
  json pinned = json::array();
  for (const PinnedRow& row : g.pinned)
    pinned.push_back({{"search", numbers(row.search)}, {"natural", numbers(row.natural)}});
  return {{"parameters", parameters},
          {"values", numbers(g.values)},
          {"free", g.free},
          {"box", {{"lower", numbers(g.box.lower)}, {"upper", numbers(g.box.upper)}}},
          {"pinned", pinned}};
}

json objective_json(const Objective& o) {
  json weights = json::array();
  for (const auto& [metric, weight] : o.weights) weights.push_back({metric, number(weight)});
  json constraints = json::array();
  for (const Constraint& c : o.constraints)
    constraints.push_back({{"scenario", c.scenario},
                           {"metric", c.metric},
                           {"sense", c.sense == ConstraintSense::at_most ? "<=" : ">="},
                           {"bound", number(c.bound)},
                           {"text", c.text}});
  json out{{"weights", weights},
           {"aggregate", o.aggregate == Aggregate::max    ? "max"
                         : o.aggregate == Aggregate::cvar ? "cvar"
                                                          : "mean"},
           {"constraints", constraints}};
  if (o.aggregate == Aggregate::cvar) out["cvar_fraction"] = number(o.cvar_fraction);
  return out;
}

// ---- JSON in: a value at a dotted path; every refusal names the path ----

class Reader {
 public:
  Reader(const json& value, std::string where, std::string path)
      : v_(value), where_(std::move(where)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw UsageError(where_ + ": " + (path_.empty() ? "the description" : path_) + ": " + what);
  }

  bool has(const std::string& key) const { return v_.is_object() && v_.contains(key); }

  Reader at(const std::string& key) const {
    if (!v_.is_object()) fail("is not an object");
    const auto it = v_.find(key);
    const std::string path = path_.empty() ? key : path_ + "." + key;
    if (it == v_.end()) Reader(v_, where_, path).fail("is missing");
    return {*it, where_, path};
  }
  std::size_t size() const {
    if (!v_.is_array()) fail("is not an array");
    return v_.size();
  }
  Reader operator[](std::size_t i) const {
    return {v_.at(i), where_, path_ + "[" + std::to_string(i) + "]"};
  }

  double number() const {
    if (v_.is_number()) return v_.get<double>();
    if (v_.is_string()) {
      const std::string s = v_.get<std::string>();
      if (s == "inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
      if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    }
    fail("is not a number (" + v_.dump() + ")");
  }
  std::vector<double> numbers() const {
    std::vector<double> out(size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = (*this)[i].number();
    return out;
  }
  std::string text() const {
    if (!v_.is_string()) fail("is not a string (" + v_.dump() + ")");
    return v_.get<std::string>();
  }
  std::uint64_t count(std::uint64_t max) const {
    if (!v_.is_number_unsigned() || v_.get<std::uint64_t>() > max)
      fail("is not a whole number from 0 to " + std::to_string(max) + " (" + v_.dump() + ")");
    return v_.get<std::uint64_t>();
  }
  // One of `names`, as its index.
  std::size_t choice(std::initializer_list<const char*> names) const {
    const std::string s = text();
    std::size_t i = 0;
    std::string known;
    for (const char* n : names) {
      if (s == n) return i;
      known += (i++ ? ", " : "") + std::string(n);
    }
    fail("'" + s + "' is none of " + known);
  }
  bool boolean() const {
    if (!v_.is_boolean()) fail("is not true or false (" + v_.dump() + ")");
    return v_.get<bool>();
  }
  const std::string& path() const { return path_; }

 private:
  const json& v_;
  std::string where_;
  std::string path_;
};

PluginIdentity identity_from(const Reader& r, PluginKind kind) {
  PluginIdentity p;
  p.kind = kind;
  if (r.at("kind").text() != to_string(kind))
    r.at("kind").fail("is '" + r.at("kind").text() + "', not '" + to_string(kind) + "'");
  p.name = r.at("name").text();
  if (p.name.empty()) r.at("name").fail("is empty");
  p.version = r.at("version").text();
  p.api_version = static_cast<std::uint32_t>(r.at("api_version").count(UINT32_MAX));
  return p;
}

Scenario scenario_from(const Reader& r, const std::string& where) {
  Scenario s;
  s.name = r.at("name").text();
  s.source = r.at("source").text();
  const Reader ref = r.at("reference");
  s.reference.kind = ref.at("kind").choice({"step", "sine"}) == 0 ? ReferenceProfile::Kind::step
                                                                  : ReferenceProfile::Kind::sine;
  s.reference.amplitude = ref.at("amplitude").number();
  s.reference.omega = ref.at("omega").number();
  s.reference.phase = ref.at("phase").number();
  s.reference.offset = ref.at("offset").number();
  s.reference.start = ref.at("start").number();
  const Reader overrides = r.at("plant_overrides");
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    const Reader pair = overrides[i];
    if (pair.size() != 2) pair.fail("is not a [name, value] pair");
    s.plant_overrides.emplace_back(pair[0].text(), pair[1].number());
  }
  s.duration = r.at("duration").number();
  s.dt = r.at("dt").number();
  const Reader initial = r.at("initial");
  const std::vector<double> x = initial.numbers();
  if (x.size() > kMaxStateDim)
    initial.fail("has " + std::to_string(x.size()) + " elements, more than the " +
                 std::to_string(kMaxStateDim) + " a state may have");
  s.initial = State(x.size());
  std::copy(x.begin(), x.end(), s.initial.begin());
  s.terminal_limit = r.at("terminal_limit").number();
  // Optional: a description of a plant without terminal windows may leave it out.
  if (r.has("terminal_bounds")) {
    const Reader bounds = r.at("terminal_bounds");
    for (std::size_t i = 0; i < bounds.size(); ++i) {
      const Reader b = bounds[i];
      if (b.size() != 4) b.fail("is not a [state, lower, upper, condition] bound");
      s.terminal_bounds.push_back({static_cast<std::size_t>(b[0].count(kMaxStateDim - 1)),
                                   b[1].number(), b[2].number(),
                                   static_cast<std::size_t>(b[3].count(kMaxStateDim + 64))});
    }
  }
  validate(s, where + ": " + r.path());
  return s;
}

FreeGainLayout gains_from(const Reader& r, const std::string& where) {
  FreeGainLayout g;
  const Reader params = r.at("parameters");
  for (std::size_t i = 0; i < params.size(); ++i) {
    const Reader p = params[i];
    ParameterSpec spec;
    spec.name = p.at("name").text();
    spec.default_value = p.at("default").number();
    spec.lower = p.at("lower").number();
    spec.upper = p.at("upper").number();
    spec.unit = p.at("unit").text();
    spec.description = p.at("description").text();
    spec.scale =
        p.at("scale").choice({"linear", "log"}) == 0 ? ParameterScale::linear : ParameterScale::log;
    g.parameters.push_back(std::move(spec));
  }
  g.values = r.at("values").numbers();
  const Reader free = r.at("free");
  for (std::size_t j = 0; j < free.size(); ++j) g.free.push_back(free[j].count(SIZE_MAX));
  const Reader box = r.at("box");
  g.box.lower = box.at("lower").numbers();
  g.box.upper = box.at("upper").numbers();
  const Reader pinned = r.at("pinned");
  for (std::size_t k = 0; k < pinned.size(); ++k)
    g.pinned.push_back({pinned[k].at("search").numbers(), pinned[k].at("natural").numbers()});
  FreeGainMap(g, where + ": " + r.path());  // refuses a layout that does not hold together
  return g;
}

// A metric name, checked as far as it can be without the plant (check_metric_name).
std::string metric_from(const Reader& r) {
  std::string name = r.text();
  try {
    check_metric_name(name, "");
  } catch (const UsageError& e) {
    r.fail(e.what());
  }
  return name;
}

Objective objective_from(const Reader& r) {
  Objective o;
  o.weights.clear();
  const Reader weights = r.at("weights");
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const Reader term = weights[i];
    if (term.size() != 2) term.fail("is not a [metric, weight] pair");
    o.weights.emplace_back(metric_from(term[0]), term[1].number());
  }
  if (o.weights.empty()) weights.fail("is empty");
  const std::size_t aggregate = r.at("aggregate").choice({"mean", "max", "cvar"});
  o.aggregate = aggregate == 0   ? Aggregate::mean
                : aggregate == 1 ? Aggregate::max
                                 : Aggregate::cvar;
  if (o.aggregate == Aggregate::cvar) o.cvar_fraction = r.at("cvar_fraction").number();
  const Reader constraints = r.at("constraints");
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const Reader c = constraints[i];
    Constraint k;
    k.scenario = c.at("scenario").text();
    k.metric = metric_from(c.at("metric"));
    k.sense = c.at("sense").choice({"<=", ">="}) == 0 ? ConstraintSense::at_most
                                                      : ConstraintSense::at_least;
    k.bound = c.at("bound").number();
    k.text = c.at("text").text();
    o.constraints.push_back(std::move(k));
  }
  return o;
}

// ---- build: the plugins checked against the description ----

// The plugin `wanted` names, checked: RunError naming it when it is another version or API
// version, or missing.
void check_plugin(const PluginRegistry& registry, const PluginIdentity& wanted) {
  const std::string what = std::string(to_string(wanted.kind)) + " '" + wanted.name + "'";
  const PluginInfo* info = registry.find(wanted.kind, wanted.name);
  if (!info) {
    std::string installed;
    for (const std::string& n : registry.names(wanted.kind))
      installed += (installed.empty() ? "" : ", ") + n;
    throw RunError(what + " version " + wanted.version + " of the problem is not installed (" +
                   to_string(wanted.kind) + "s here: " + (installed.empty() ? "none" : installed) +
                   ")");
  }
  if (info->version != wanted.version)
    throw RunError(info->path.string() + ": " + what + " is version " + info->version +
                   ", the problem needs version " + wanted.version);
  if (info->api_version != wanted.api_version)
    throw RunError(info->path.string() + ": " + what + " is built for plugin API " +
                   std::to_string(info->api_version) + ", the problem for API " +
                   std::to_string(wanted.api_version));
}

std::shared_ptr<const Plant> plant_from(const std::shared_ptr<const PlantFactory>& factory,
                                        const PlantShape& shape, std::span<const double> values,
                                        const std::string& what) {
  const std::size_t n = factory->parameters().size();
  if (values.size() != n)
    throw RunError("the problem's " + what + " has " + std::to_string(values.size()) +
                   " plant values, the plant " + std::to_string(n) + " parameters");
  std::shared_ptr<const Plant> plant = make_plant(factory, values);
  if (plant->shape().size() != shape.size())
    throw RunError("the plant's shape() has " + std::to_string(plant->shape().size()) +
                   " states, its factory's shape() " + std::to_string(shape.size()));
  return plant;
}

}  // namespace

PluginIdentity plugin_identity(const PluginInfo& info) {
  return {info.kind, info.name, info.version, info.api_version};
}

json to_json(const PluginIdentity& p) {
  return {{"kind", to_string(p.kind)},
          {"name", p.name},
          {"version", p.version},
          {"api_version", p.api_version}};
}

json to_json(const ProblemDescription& d) {
  json cases = json::array();
  for (const ProblemDescription::Case& c : d.cases)
    cases.push_back(
        {{"scenario", scenario_json(c.scenario)}, {"plant_values", numbers(c.plant_values)}});
  return {{"plant", to_json(d.plant)},
          {"controller", to_json(d.controller)},
          {"model_values", numbers(d.model_values)},
          {"cases", cases},
          {"gains", gains_json(d.gains)},
          {"objective", objective_json(d.objective)},
          {"lanes", d.lanes}};
}

ProblemDescription problem_description_from_json(const json& doc, const std::string& where) {
  const Reader r(doc, where, "");
  ProblemDescription d;
  d.plant = identity_from(r.at("plant"), PluginKind::plant);
  d.controller = identity_from(r.at("controller"), PluginKind::controller);
  d.model_values = r.at("model_values").numbers();
  const Reader cases = r.at("cases");
  if (cases.size() == 0) cases.fail("is empty (a problem needs a scenario)");
  for (std::size_t j = 0; j < cases.size(); ++j)
    d.cases.push_back(
        {scenario_from(cases[j].at("scenario"), where), cases[j].at("plant_values").numbers()});
  d.gains = gains_from(r.at("gains"), where);
  d.objective = objective_from(r.at("objective"));
  d.lanes = r.at("lanes").boolean();
  return d;
}

EvaluationProblem build_evaluation_problem(const PluginRegistry& registry,
                                           const ProblemDescription& d) {
  check_plugin(registry, d.plant);
  check_plugin(registry, d.controller);
  const std::shared_ptr<const PlantFactory> plant_factory = registry.plant(d.plant.name);
  const std::shared_ptr<const ControllerFactory> controller =
      registry.controller(d.controller.name);
  const PlantShape shape = plant_factory->shape();
  controller->check_plant(shape);
  const std::string watched = watched_state_name(shape);
  try {
    for (const auto& [metric, weight] : d.objective.weights) check_metric_name(metric, watched);
    for (const Constraint& c : d.objective.constraints) check_metric_name(c.metric, watched);
  } catch (const UsageError& e) {
    throw RunError("the problem's objective: " + std::string(e.what()));
  }
  EvaluationProblem out;
  out.plant_plugin = plugin_label(*registry.find(PluginKind::plant, d.plant.name));
  out.controller_plugin = plugin_label(*registry.find(PluginKind::controller, d.controller.name));
  out.model = plant_from(plant_factory, shape, d.model_values, "model");
  // By name: the list the controller searches for this model (its defaults and box are the
  // layout's business), so that the layout's vector is the one create() reads.
  const ParameterList declared = controller->parameters_for_model(*out.model);
  bool same = declared.size() == d.gains.parameters.size();
  for (std::size_t i = 0; same && i < declared.size(); ++i)
    same = declared[i].name == d.gains.parameters[i].name;
  if (!same)
    throw RunError("controller '" + d.controller.name + "' has the parameters " +
                   parameter_names(declared) + ", the problem " +
                   parameter_names(d.gains.parameters));
  for (const ProblemDescription::Case& c : d.cases) {
    if (c.scenario.initial.size() != shape.size())
      throw RunError("the problem's scenario '" + c.scenario.name + "' starts from " +
                     std::to_string(c.scenario.initial.size()) + " states, the plant has " +
                     std::to_string(shape.size()));
    out.cases.push_back({c.scenario, plant_from(plant_factory, shape, c.plant_values,
                                                "scenario '" + c.scenario.name + "'")});
  }
  out.controller = restrict_to_free(controller, FreeGainMap(d.gains, "the problem's gains"));
  out.objective = d.objective;
  out.lanes = d.lanes;
  return out;
}

}  // namespace tuner
