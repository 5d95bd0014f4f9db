// tuner._engine: the engine (engine/, tuner::engine) run inside Python. The tuner package
// (tuner/) hands its keywords over as the engine's given values, [option, keyword, value] in
// JSON, loaded into the request store as a config file's keys are (each named "keyword NAME" in
// errors): the defaults and the validation are the command's, from the same option table; a
// config dict comes as JSON and is loaded as a --config file's object is.
// UsageError becomes ValueError and RunError RuntimeError, with the engine's message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>

#include "engine.hpp"
#include "plugins_listing.hpp"
#include "registry_setup.hpp"
#include "request_options.hpp"
#include "simulate_request.hpp"
#include "tuner/error.hpp"
#include "tuner/version.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace {

using tuner::app::RequestValues;

const tuner::app::OptionList& command_options(const std::string& command) {
  if (command == "tune") return tuner::app::tune_options();
  if (command == "simulate") return tuner::app::simulate_options();
  if (command == "plugins") return tuner::app::plugins_options();
  throw tuner::UsageError("no command '" + command + "'");
}

// The keywords given, as the package lists them: [[option, keyword, value], ...] in JSON text.
RequestValues given_values(const std::string& command, const std::string& keywords_json) {
  RequestValues given(command_options(command));
  for (const json& item : json::parse(keywords_json)) {
    const std::string option = item.at(0).get<std::string>();
    const std::string where = "keyword " + item.at(1).get<std::string>();
    const json& value = item.at(2);
    if (!value.is_array()) {
      given.load_value(option, value, where);
      continue;
    }
    // Each item named with its text, as the command line names "--set M=10".
    std::vector<tuner::app::Given> items;
    for (const json& v : value)
      items.push_back({v.get<std::string>(), where + " " + v.get<std::string>()});
    given.set_list(option, std::move(items));
  }
  return given;
}

// The option table for the package: [(name, "scalar" | "list" | "flag")] in the table's order.
std::vector<std::pair<std::string, std::string>> option_kinds(const std::string& command) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const tuner::app::RequestOption& o : command_options(command))
    out.emplace_back(o.name, o.kind == tuner::app::ValueKind::flag   ? "flag"
                             : o.kind == tuner::app::ValueKind::list ? "list"
                                                                     : "scalar");
  return out;
}

// Through JSON text, so a value is exactly what json.load gives for the file the command writes
// (a non-finite number is null there too).
py::object to_python(const json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

// Calls into Python from the thread running the tuning loop, with the GIL held only for the call.
// A Python exception (KeyboardInterrupt from Ctrl-C, or one the callback raises) stops the run
// after the batch in flight; it is raised again once the run has returned.
class TuneCalls {
 public:
  explicit TuneCalls(py::object callback) : callback_(std::move(callback)) {}

  void between_batches() {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) keep_error();
  }

  void after_iteration(const json& entry) {
    if (callback_.is_none() || stop_.load()) return;
    py::gil_scoped_acquire gil;
    try {
      const py::object answer = callback_(to_python(entry));
      // None goes on; any other false value stops.
      if (!answer.is_none() && !PyObject_IsTrue(answer.ptr())) {
        stopped_by_callback_ = true;
        stop_.store(true);
      }
    } catch (py::error_already_set& e) {
      error_.emplace(std::move(e));
      stop_.store(true);
    }
  }

  const std::atomic<bool>* stop() const { return &stop_; }
  bool stopped_by_callback() const { return stopped_by_callback_; }
  // With the GIL held, after the run.
  void raise_kept_error() {
    if (error_) throw std::move(*error_);
  }

 private:
  void keep_error() {
    error_.emplace();  // takes the pending Python error
    stop_.store(true);
  }

  py::object callback_;
  std::atomic<bool> stop_{false};
  bool stopped_by_callback_ = false;
  std::optional<py::error_already_set> error_;
};

// config={...}: the object (JSON text from json.dumps) loaded where a --config file would be,
// with the same keys and checks; the keywords, which are the command line, win over it.
std::function<void(tuner::app::RequestValues&)> configuration(const std::string& config_text) {
  if (config_text.empty()) return nullptr;
  return [config = json::parse(config_text)](tuner::app::RequestValues& request) {
    request.load_config(config, "config={...}");
  };
}

py::object tune(const std::string& keywords, py::object callback, const std::string& config_text) {
  TuneCalls calls(std::move(callback));
  json report;
  tuner::app::TuneHooks hooks;
  hooks.configure = configuration(config_text);
  hooks.stop = calls.stop();
  hooks.report = &report;
  hooks.on_batch = [&] { calls.between_batches(); };
  hooks.on_iteration = [&](const json& entry) { calls.after_iteration(entry); };
  hooks.err = &std::cerr;      // warnings, as the command gives them
  hooks.every_problem = true;  // a Python caller fixes all of its keywords at once
  const RequestValues given = given_values("tune", keywords);
  {
    py::gil_scoped_release release;
    tuner::app::tune(given, hooks);
  }
  calls.raise_kept_error();
  if (report.is_null()) throw tuner::RunError("the tune command wrote no report");
  if (calls.stopped_by_callback()) report["stop_reason"] = "callback";
  return to_python(report);
}

py::dict simulate(const std::string& keywords) {
  tuner::app::SimulateCapture capture;
  // A Python caller fixes all of its keywords at once, as tune's (TuneHooks::every_problem).
  const tuner::app::SimulateRequest request = tuner::app::resolve_simulate_request(
      given_values("simulate", keywords), tuner::app::Problems::every);
  {
    py::gil_scoped_release release;
    tuner::app::simulate(request, &capture, nullptr, &std::cerr);
  }
  py::dict columns;
  for (const auto& [name, values] : capture.trajectory)
    columns[py::str(name)] = py::array_t<double>(values.size(), values.data());
  py::dict out = to_python(capture.summary);
  out["trajectory"] = columns;
  return out;
}

py::object plugins(const std::string& keywords) {
  return to_python(
      tuner::app::plugins_listing(tuner::app::make_registry(given_values("plugins", keywords))));
}

// The problem a tune request describes, kept to evaluate many batches of full gain vectors
// (the controller's parameters in order, as `tuner simulate --gains`) on one oneTBB arena.
class Evaluation {
 public:
  Evaluation(const std::string& keywords, const std::string& config_text) {
    tuner::app::PlanHooks hooks;
    hooks.configure = configuration(config_text);
    const RequestValues given = given_values("tune", keywords);
    {
      py::gil_scoped_release release;
      const tuner::app::TunePlan plan =
          tuner::app::plan(given, hooks, tuner::app::PlanDepth::problem);
      const tuner::app::Problem& problem = plan.problem.problem;
      problem_ = problem.evaluation;
      problem_.controller = problem.controller_factory;
      controller_ = problem.controller_factory;
      params_ = problem.controller_parameters;  // for this plant (parameters_for)
      threads_ = plan.request.threads;
    }
    evaluator_ = tuner::make_tbb_evaluator(threads_);
    evaluator_->prepare_local(std::move(problem_));
  }

  using Gains = py::array_t<double, py::array::c_style | py::array::forcecast>;

  py::array_t<double> costs(const Gains& gains) {
    const tuner::Batch batch = checked_batch(gains);
    tuner::BatchResult result;
    if (batch.size() > 0) {
      py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(mutex_);  // one batch at a time on the arena
      evaluator_->evaluate_batch(batch, result);
    }
    return py::array_t<double>(result.costs.size(), result.costs.data());
  }

  // For bench/python_evaluator.py: the best wall time of `repeats` evaluations of the batch by
  // the engine's evaluator alone (the batch made once, in C++), the reference that costs() is
  // measured against on the same batch.
  double engine_seconds(const Gains& gains, int repeats) {
    const tuner::Batch batch = checked_batch(gains);
    tuner::BatchResult result;
    double best = std::numeric_limits<double>::infinity();
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(mutex_);
    for (int r = 0; r < repeats; ++r) {
      const auto start = std::chrono::steady_clock::now();
      evaluator_->evaluate_batch(batch, result);
      best = std::min(
          best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return best;
  }

  std::vector<std::string> parameter_names() const {
    std::vector<std::string> names;
    for (const auto& p : params_) names.push_back(p.name);
    return names;
  }
  std::vector<std::pair<double, double>> search_box() const {
    std::vector<std::pair<double, double>> box;
    for (const auto& p : params_) box.emplace_back(p.lower, p.upper);
    return box;
  }
  int threads() const { return evaluator_->threads(); }

 private:
  // The rows of `gains`, each checked to be finite (a full parameter vector, in order).
  tuner::Batch checked_batch(const Gains& gains) const {
    if (gains.ndim() != 2)
      throw tuner::UsageError("gains: expected an array of shape (n, " +
                              std::to_string(params_.size()) + "), got " +
                              std::to_string(gains.ndim()) + " dimension(s)");
    const auto n = static_cast<std::size_t>(gains.shape(0));
    const auto d = static_cast<std::size_t>(gains.shape(1));
    if (d != params_.size())
      throw tuner::UsageError("gains: expected " + std::to_string(params_.size()) +
                              " columns, the controller's parameters in order (" +
                              tuner::parameter_names(params_) + "), got " + std::to_string(d));
    tuner::Batch batch(n, d);
    const double* data = gains.data();
    for (std::size_t i = 0; i < n; ++i) {
      std::copy(data + i * d, data + (i + 1) * d, batch.row(i).begin());
      tuner::check_values(params_, batch.row(i), "gains[" + std::to_string(i) + "]");
    }
    return batch;
  }

  tuner::EvaluationProblem problem_;
  std::shared_ptr<const tuner::ControllerFactory> controller_;
  tuner::ParameterList params_;
  int threads_ = 0;
  std::unique_ptr<tuner::Evaluator> evaluator_;
  std::mutex mutex_;
};

}  // namespace

PYBIND11_MODULE(_engine, m) {
  m.doc() = "The tuner engine's commands in-process; use the tuner package, not this module.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const tuner::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const tuner::RunError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  m.attr("__version__") = tuner::kToolVersion;  // tuner.__version__: the command's --version
  m.def("options", &option_kinds, py::arg("command"));
  m.def("tune", &tune, py::arg("keywords"), py::arg("callback"), py::arg("config_text") = "");
  m.def("simulate", &simulate, py::arg("keywords"));
  m.def("plugins", &plugins, py::arg("keywords"));
  py::class_<Evaluation>(m, "Evaluation")
      .def(py::init<std::string, std::string>(), py::arg("keywords"), py::arg("config_text") = "")
      .def("costs", &Evaluation::costs, py::arg("gains"))
      .def("engine_seconds", &Evaluation::engine_seconds, py::arg("gains"), py::arg("repeats"))
      .def_property_readonly("parameters", &Evaluation::parameter_names)
      .def_property_readonly("bounds", &Evaluation::search_box)
      .def_property_readonly("threads", &Evaluation::threads);
}
