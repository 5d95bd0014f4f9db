#include "tune_request.hpp"

#include <cmath>
#include <filesystem>
#include <span>

#include "margin_constraints.hpp"
#include "registry_setup.hpp"
#include "tune_worker.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/objective.hpp"
#include "tuner/parameter.hpp"

namespace tuner::app {

namespace {

// One step of the resolution: some options of the store into the request. Each throws
// UsageError for the first problem of its options and reads nothing another step writes, so
// that validate() can go on after a step that failed.
using Step = void (*)(const RequestValues& r, TuneRequest& s);

constexpr Step kSteps[] = {
    [](const RequestValues& r, TuneRequest& s) {
      s.spec.plant = r.text("plant", kDefaultPlant);
      s.spec.controller = r.text("controller", kDefaultTuneController);
      s.optimizer_name = r.text("optimizer", kDefaultOptimizer);
      s.spec.scenarios.clear();
      for (const Given& g : r.list("scenario")) s.spec.scenarios.push_back(g.text);
      if (s.spec.scenarios.empty()) s.spec.scenarios = {"step"};
      s.spec.settings = problem_settings(r);
    },
    [](const RequestValues& r, TuneRequest& s) {
      s.cost_text = r.text("cost", "ise");
      const auto cost_where = r.scalar("cost");
      s.cost_where = cost_where ? cost_where->where : "--cost";
      // Names of the watched state's metrics (max_abs_<state>) are checked once the plant is
      // known.
      try {
        s.spec.objective.weights = parse_cost(s.cost_text, s.cost_where, "");
      } catch (const UsageError& e) {
        s.unparsed_costs.push_back({s.cost_text, s.cost_where});
        if (s.unparsed_error.empty()) s.unparsed_error = e.what();
      }
    },
    [](const RequestValues& r, TuneRequest& s) {
      if (const auto a = r.scalar("aggregate"))
        parse_aggregate_into(a->text, a->where, s.spec.objective);
    },
    [](const RequestValues& r, TuneRequest& s) {
      for (const Given& g : r.list("constraint")) {
        if (std::optional<Constraint> margin = parse_margin_constraint(g.text, g.where)) {
          s.margin_constraints.push_back(std::move(*margin));
          s.margin_sources.push_back(g.where);
          continue;
        }
        try {
          s.spec.objective.constraints.push_back(parse_constraint(g.text, g.where, ""));
          s.constraint_sources.push_back(g.where);
        } catch (const UsageError& e) {
          s.unparsed_constraints.push_back(g);
          if (s.unparsed_error.empty()) s.unparsed_error = e.what();
        }
      }
    },
    [](const RequestValues& r, TuneRequest& s) {
      s.warm_start = !r.flag("no-warm-start");
      s.initial = r.list("initial");
      s.initial_from = r.scalar("initial-from");
    },
    [](const RequestValues& r, TuneRequest& s) {
      for (const Given& g : r.list("bounds")) {
        const auto [name, range] = split_assignment(g.text, g.where);
        const std::size_t colon = range.find(':');
        if (colon == std::string::npos)
          throw UsageError(g.where + ": bounds must be NAME=LO:HI, not '" + g.text + "'");
        s.bounds.push_back({name, parse_number(range.substr(0, colon), g.where),
                            parse_number(range.substr(colon + 1), g.where), g.where});
      }
    },
    [](const RequestValues& r, TuneRequest& s) {
      for (const Given& g : r.list("scale"))
        s.scales.push_back(parse_scale_setting(g.text, g.where));
    },
    [](const RequestValues& r, TuneRequest& s) {
      for (const NamedNumber& n : named_numbers(r.list("fix")))
        s.fixed.push_back({n.name, n.value, n.where});
    },
    [](const RequestValues& r, TuneRequest& s) { s.options = named_numbers(r.list("opt")); },
    [](const RequestValues& r, TuneRequest& s) {
      s.iterations = r.count("iterations", 1, 1'000'000);
    },
    [](const RequestValues& r, TuneRequest& s) {
      s.population = r.count("population", 2, 100'000);
    },
    [](const RequestValues& r, TuneRequest& s) {
      s.max_evaluations = r.count("max-evaluations", 1, 1'000'000'000);
      if (const auto m = r.scalar("max-evaluations")) s.max_evaluations_where = m->where;
    },
    [](const RequestValues& r, TuneRequest& s) { s.target_cost = r.number("target-cost"); },
    [](const RequestValues& r, TuneRequest& s) {
      if (const auto t = r.number("time-limit")) {
        if (*t <= 0.0)
          throw UsageError(r.scalar("time-limit")->where + ": must be positive seconds");
        s.time_limit = *t;
      }
    },
    [](const RequestValues& r, TuneRequest& s) {
      if (const auto seed = r.count("seed", 0, UINT64_MAX)) s.seed = *seed;
    },
    [](const RequestValues& r, TuneRequest& s) {
      if (const auto t = r.scalar("threads")) {
        const double v = parse_number(t->text, t->where);
        if (v < 1 && v == std::floor(v))
          throw UsageError(t->where + " " + t->text + ": must be >= 1");
        if (v < 1 || v > 1024 || v != static_cast<int>(v))
          throw UsageError(t->where + ": '" + t->text + "' is not a thread count from 1 to 1024");
        s.threads = static_cast<int>(v);
      }
    },
    [](const RequestValues& r, TuneRequest& s) {
      if (const auto e = r.scalar("evaluator")) {
        if (e->text != "tbb" && e->text != "mpi")
          throw UsageError(e->where + ": '" + e->text + "' is no evaluator (tbb or mpi)");
        s.evaluator = e->text;
        s.evaluator_where = e->where;
      }
    },
    [](const RequestValues& r, TuneRequest& s) {
      if (const auto t = r.number("worker-timeout")) {
        if (!(*t > 0.0) || !std::isfinite(*t))
          throw UsageError(r.scalar("worker-timeout")->where + ": must be positive seconds");
        s.mpi.worker_timeout_s = *t;
      }
    },
    [](const RequestValues& r, TuneRequest& s) {
      if (const auto l = r.scalar("on-worker-loss")) {
        if (l->text != "continue" && l->text != "abort")
          throw UsageError(l->where + ": '" + l->text + "' is not continue or abort");
        s.mpi.survive_loss = l->text == "continue";
      }
    },
    [](const RequestValues& r, TuneRequest& s) {
      if (const auto m = r.scalar("mpi-root-evaluates")) {
        if (m->text != "true" && m->text != "false")
          throw UsageError(m->where + ": '" + m->text + "' is not true or false");
        s.mpi.root_evaluates = m->text == "true";
      }
    },
    [](const RequestValues& r, TuneRequest& s) {
      if (const auto l = r.scalar("lanes")) {
        if (l->text != "on" && l->text != "off")
          throw UsageError(l->where + ": '" + l->text + "' is not on or off");
        s.lanes = l->text == "on";
      }
    },
    [](const RequestValues& r, TuneRequest& s) {
      s.report_path = r.text("report", "tuner-report.json");
      s.checkpoint_path = r.text("checkpoint", r.text("resume", ""));
      s.quiet = r.flag("quiet");
    },
    [](const RequestValues& r, TuneRequest& s) { s.verify = verify_options(r); },
    [](const RequestValues& r, TuneRequest& s) { s.vary = vary_options(r); },
    [](const RequestValues& r, TuneRequest& s) {
      if (const auto n = r.scalar("samples")) {
        s.samples = n->text;
        try {
          s.trajectory_points = n->text == "all" ? 0 : *r.count("samples", 2, 1'000'000'000);
        } catch (const UsageError& e) {
          throw UsageError(std::string(e.what()) + " (a count of samples, or all)");
        }
      }
    },
    [](const RequestValues& r, TuneRequest& s) {
      // Stored resolved, so that the report names them and a resume from another working
      // folder finds them (make_registry checks that they exist).
      for (const Given& d : r.list("plugin-dir"))
        s.plugin_dirs.push_back(
            d.text.empty() ? d.text
                           : std::filesystem::absolute(d.text).lexically_normal().string());
    },
};

}  // namespace

std::vector<std::string> validate(const RequestValues& given) {
  std::vector<std::string> problems;
  TuneRequest request;
  for (const Step step : kSteps) {
    try {
      step(given, request);
    } catch (const UsageError& e) {
      problems.emplace_back(e.what());
    }
  }
  return problems;
}

TuneRequest resolve_tune_request(const RequestValues& given) {
  TuneRequest request;
  for (const Step step : kSteps) step(given, request);
  request.mpi.worker_request = worker_request_json(request, given);
  return request;
}

nlohmann::json identity_json(const TuneRequest& s) {
  using nlohmann::json;
  json set = json::object(), fix = json::object(), scale = json::object();
  for (const Setting& v : s.spec.settings) set[v.key] = v.value;
  for (const FixSetting& f : s.fixed) fix[f.name] = f.value;
  for (const ScaleSetting& k : s.scales) scale[k.name] = to_string(k.scale);
  json c{{"plant", s.spec.plant},
         {"controller", s.spec.controller},
         {"optimizer", s.optimizer_name},
         {"scenario", s.spec.scenarios},
         {"aggregate", aggregate_text(s.spec.objective)},
         {"cost", s.cost_text},
         {"seed", s.seed},
         {"set", set},
         {"fix", fix},
         {"scale", scale}};
  json bounds = json::object(), opt = json::object();
  for (const BoundSetting& b : s.bounds) bounds[b.name] = {b.lower, b.upper};
  for (const NamedNumber& o : s.options) opt[o.name] = o.value;
  if (!bounds.empty()) c["bounds"] = bounds;
  if (!opt.empty()) c["opt"] = opt;
  if (s.iterations) c["iterations"] = *s.iterations;
  if (s.population) c["population"] = *s.population;
  json constraints = json::array();
  for (const Constraint& k : s.spec.objective.constraints) constraints.push_back(k.text);
  for (const Constraint& k : s.margin_constraints) constraints.push_back(k.text);
  if (!constraints.empty()) c["constraint"] = constraints;
  if (!s.warm_start) c["no-warm-start"] = true;
  json initial = json::array();
  for (const Given& row : s.initial) initial.push_back(row.text);
  if (!initial.empty()) c["initial"] = initial;
  if (s.initial_from) c["initial-from"] = s.initial_from->text;
  if (s.max_evaluations) c["max-evaluations"] = *s.max_evaluations;
  if (s.target_cost) c["target-cost"] = *s.target_cost;
  if (s.time_limit > 0.0) c["time-limit"] = s.time_limit;
  if (!s.plugin_dirs.empty()) c["plugin-dir"] = s.plugin_dirs;
  if (s.samples) c["samples"] = *s.samples;
  if (!s.lanes) c["lanes"] = "off";
  if (s.verify.horizon_s) c["verify-horizon"] = *s.verify.horizon_s;
  if (s.verify.required) c["require-verified"] = true;
  add_vary_config(c, s.vary);
  return c;
}

nlohmann::json to_json(const TuneRequest& s) {
  nlohmann::json c = identity_json(s);
  if (s.threads > 0) c["threads"] = s.threads;
  c["evaluator"] = s.evaluator;
  if (s.mpi.worker_timeout_s > 0.0) c["worker-timeout"] = s.mpi.worker_timeout_s;
  c["on-worker-loss"] = s.mpi.survive_loss ? "continue" : "abort";
  c["mpi-root-evaluates"] = s.mpi.root_evaluates ? "true" : "false";
  c["report"] = s.report_path;
  if (!s.checkpoint_path.empty()) c["checkpoint"] = s.checkpoint_path;
  if (s.quiet) c["quiet"] = true;
  return c;
}

TuneRequest tune_request_from_json(const nlohmann::json& doc, const std::string& where) {
  RequestValues given(tune_options());
  given.load_config(doc, where);
  return resolve_tune_request(given);
}

}  // namespace tuner::app
