#include "fmu_instance.hpp"

#include <dlfcn.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include "fmu_archive.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::fmu {

namespace {

constexpr int kMaxEventIterations = 1000;  // an FMU that never settles is refused, not waited on

extern "C" void log_message(fmi2::ComponentEnvironment env, fmi2::String, fmi2::Status status,
                            fmi2::String category, fmi2::String message, ...) {
  if (env == nullptr || message == nullptr) return;
  char text[1024];
  va_list args;
  va_start(args, message);
  std::vsnprintf(text, sizeof text, message, args);  // bounded: an FMU's message cannot overflow
  va_end(args);
  try {
    static_cast<Instance*>(env)->log(status, category, text);
  } catch (...) {  // a callback must not throw into the FMU's C code
  }
}

extern "C" void* allocate_memory(std::size_t n, std::size_t size) { return std::calloc(n, size); }
extern "C" void free_memory(void* p) { std::free(p); }

template <class F>
void find_function(void* library, const std::string& prefix, const char* name, F& out,
                   const std::string& where) {
  // A binary exports fmi2Xxx, or <modelIdentifier>_fmi2Xxx when compiled with a prefix.
  void* f = ::dlsym(library, name);
  if (f == nullptr) f = ::dlsym(library, (prefix + "_" + name).c_str());
  if (f == nullptr) throw UsageError(where + ": its binary does not export " + name);
  out = reinterpret_cast<F>(f);
}

}  // namespace

std::shared_ptr<const UnpackedFmu> UnpackedFmu::open(const std::filesystem::path& fmu,
                                                     std::optional<fmi2::Type> type) {
  auto out = std::make_shared<UnpackedFmu>();
  out->file_ = fmu;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(fmu, ec)) throw UsageError(out->where() + ": no such file");
  out->folder_ = std::make_unique<TempFolder>();
  unzip(fmu, out->folder_->path());
  out->description_ = read_model_description(out->folder_->path() / "modelDescription.xml", fmu);
  const ModelDescription& d = out->description_;
  if (!type) type = d.model_exchange ? fmi2::kModelExchange : fmi2::kCoSimulation;
  const std::optional<std::string>& id =
      *type == fmi2::kModelExchange ? d.model_exchange : d.co_simulation;
  if (!id)
    throw UsageError(out->where() + ": does not implement " +
                     (*type == fmi2::kModelExchange ? "Model Exchange" : "Co-Simulation"));
  out->type_ = *type;
  const std::filesystem::path binary =
      out->folder_->path() / "binaries" / "linux64" / (*id + ".so");
  if (!std::filesystem::is_regular_file(binary, ec))
    throw UsageError(out->where() + ": has no binary for this platform (binaries/linux64/" + *id +
                     ".so)");
  // Local: two FMUs with the same function names do not bind to each other's.
  void* library = ::dlopen(binary.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = ::dlerror();
    throw UsageError(out->where() + ": its binary cannot be loaded (" + (why ? why : "?") + ")");
  }
  const std::string& w = out->where();
  Functions& f = out->functions_;
  find_function(library, *id, "fmi2Instantiate", f.instantiate, w);
  find_function(library, *id, "fmi2FreeInstance", f.free_instance, w);
  find_function(library, *id, "fmi2SetupExperiment", f.setup_experiment, w);
  find_function(library, *id, "fmi2EnterInitializationMode", f.enter_initialization_mode, w);
  find_function(library, *id, "fmi2ExitInitializationMode", f.exit_initialization_mode, w);
  find_function(library, *id, "fmi2Terminate", f.terminate, w);
  find_function(library, *id, "fmi2GetReal", f.get_real, w);
  find_function(library, *id, "fmi2SetReal", f.set_real, w);
  if (*type == fmi2::kModelExchange) {
    find_function(library, *id, "fmi2EnterEventMode", f.enter_event_mode, w);
    find_function(library, *id, "fmi2NewDiscreteStates", f.new_discrete_states, w);
    find_function(library, *id, "fmi2EnterContinuousTimeMode", f.enter_continuous_time_mode, w);
    find_function(library, *id, "fmi2CompletedIntegratorStep", f.completed_integrator_step, w);
    find_function(library, *id, "fmi2SetTime", f.set_time, w);
    find_function(library, *id, "fmi2SetContinuousStates", f.set_continuous_states, w);
    find_function(library, *id, "fmi2GetDerivatives", f.get_derivatives, w);
    find_function(library, *id, "fmi2GetEventIndicators", f.get_event_indicators, w);
    find_function(library, *id, "fmi2GetContinuousStates", f.get_continuous_states, w);
  } else {
    find_function(library, *id, "fmi2DoStep", f.do_step, w);
  }
  out->resource_uri_ = "file://" + (out->folder_->path() / "resources").string();
  return out;
}

// Every call into the FMU goes through here: a C++ exception from its library is a failure too.
#define TUNER_FMU_CALL(expr, name, t)                      \
  do {                                                     \
    int status_ = fmi2::kError;                            \
    try {                                                  \
      status_ = (expr);                                    \
    } catch (...) {                                        \
      last_message_ = "its library threw a C++ exception"; \
    }                                                      \
    check(status_, name, t);                               \
  } while (false)

Instance::Instance(std::shared_ptr<const UnpackedFmu> fmu,
                   std::span<const fmi2::ValueReference> refs, std::span<const double> values)
    : fmu_(std::move(fmu)) {
  callbacks_ = {log_message, allocate_memory, free_memory, nullptr, this};
  const Functions& f = fmu_->functions();
  const ModelDescription& d = fmu_->description();
  try {
    component_ =
        f.instantiate(d.model_name.c_str(), fmu_->type(), d.guid.c_str(),
                      fmu_->resource_uri().c_str(), &callbacks_, fmi2::kFalse, fmi2::kFalse);
  } catch (...) {
    component_ = nullptr;
  }
  if (component_ == nullptr)
    throw RunError(fmu_->where() + ": fmi2Instantiate failed" +
                   (last_message_.empty() ? "" : " (" + last_message_ + ")"));
  // The destructor does not run for a constructor that throws: free the instance here.
  try {
    TUNER_FMU_CALL(f.setup_experiment(component_, fmi2::kFalse, 0.0, 0.0, fmi2::kFalse, 0.0),
                   "fmi2SetupExperiment", 0.0);
    if (!refs.empty()) set_real(refs, values);
    TUNER_FMU_CALL(f.enter_initialization_mode(component_), "fmi2EnterInitializationMode", 0.0);
    TUNER_FMU_CALL(f.exit_initialization_mode(component_), "fmi2ExitInitializationMode", 0.0);
    if (fmu_->type() == fmi2::kModelExchange) {
      // The FMU is in event mode after initialization (section 3.2.1): settle it, then integrate.
      event_iteration(0.0);
      TUNER_FMU_CALL(f.enter_continuous_time_mode(component_), "fmi2EnterContinuousTimeMode", 0.0);
    }
  } catch (...) {
    fmu_->functions().free_instance(component_);
    throw;
  }
}

Instance::~Instance() {
  try {
    fmu_->functions().free_instance(component_);
  } catch (...) {  // nothing to do about an FMU that throws while freeing
  }
}

void Instance::log(int status, const char* category, const char* message) {
  (void)category;
  if (status >= fmi2::kWarning) last_message_ = message;
}

void Instance::check(int status, const char* function, double t) {
  if (status == fmi2::kOK || status == fmi2::kWarning) return;
  const char* name = status == fmi2::kDiscard   ? "fmi2Discard"
                     : status == fmi2::kError   ? "fmi2Error"
                     : status == fmi2::kFatal   ? "fmi2Fatal"
                     : status == fmi2::kPending ? "fmi2Pending"
                                                : "an unknown status";
  throw RunError(fmu_->where() + ": " + function + " returned " + name +
                 (t >= 0.0 ? " at t = " + format_number(t) + " s" : "") +
                 (last_message_.empty() ? "" : " (" + last_message_ + ")"));
}

void Instance::set_real(std::span<const fmi2::ValueReference> refs,
                        std::span<const double> values) {
  TUNER_FMU_CALL(fmu_->functions().set_real(component_, refs.data(), refs.size(), values.data()),
                 "fmi2SetReal", -1.0);
}

void Instance::get_real(std::span<const fmi2::ValueReference> refs, std::span<double> values) {
  TUNER_FMU_CALL(fmu_->functions().get_real(component_, refs.data(), refs.size(), values.data()),
                 "fmi2GetReal", -1.0);
}

void Instance::set_time(double t) {
  TUNER_FMU_CALL(fmu_->functions().set_time(component_, t), "fmi2SetTime", t);
}

void Instance::set_states(std::span<const double> x) {
  TUNER_FMU_CALL(fmu_->functions().set_continuous_states(component_, x.data(), x.size()),
                 "fmi2SetContinuousStates", -1.0);
}

void Instance::get_states(std::span<double> x) {
  TUNER_FMU_CALL(fmu_->functions().get_continuous_states(component_, x.data(), x.size()),
                 "fmi2GetContinuousStates", -1.0);
}

void Instance::get_derivatives(std::span<double> dx) {
  TUNER_FMU_CALL(fmu_->functions().get_derivatives(component_, dx.data(), dx.size()),
                 "fmi2GetDerivatives", -1.0);
}

void Instance::get_event_indicators(std::span<double> z) {
  TUNER_FMU_CALL(fmu_->functions().get_event_indicators(component_, z.data(), z.size()),
                 "fmi2GetEventIndicators", -1.0);
}

bool Instance::completed_integrator_step(double t) {
  fmi2::Boolean enter = fmi2::kFalse, terminate = fmi2::kFalse;
  TUNER_FMU_CALL(
      fmu_->functions().completed_integrator_step(component_, fmi2::kTrue, &enter, &terminate),
      "fmi2CompletedIntegratorStep", t);
  if (terminate)
    throw RunError(fmu_->where() + ": the FMU ended the simulation at t = " + format_number(t) +
                   " s (terminateSimulation)");
  return enter != fmi2::kFalse;
}

void Instance::event_iteration(double t) {
  fmi2::EventInfo info{};
  info.new_discrete_states_needed = fmi2::kTrue;
  bool states_changed = false;
  for (int i = 0; info.new_discrete_states_needed; ++i) {
    if (i == kMaxEventIterations)
      throw RunError(fmu_->where() + ": the event iteration at t = " + format_number(t) +
                     " s did not settle in " + std::to_string(kMaxEventIterations) + " steps");
    info = {};
    TUNER_FMU_CALL(fmu_->functions().new_discrete_states(component_, &info),
                   "fmi2NewDiscreteStates", t);
    if (info.terminate_simulation)
      throw RunError(fmu_->where() + ": the FMU ended the simulation at t = " + format_number(t) +
                     " s (terminateSimulation)");
    states_changed |= info.values_of_continuous_states_changed != fmi2::kFalse;
  }
  next_event_ =
      info.next_event_time_defined ? std::optional<double>(info.next_event_time) : std::nullopt;
  last_event_changed_states_ = states_changed;
}

bool Instance::handle_event(double t) {
  const Functions& f = fmu_->functions();
  TUNER_FMU_CALL(f.enter_event_mode(component_), "fmi2EnterEventMode", t);
  event_iteration(t);
  TUNER_FMU_CALL(f.enter_continuous_time_mode(component_), "fmi2EnterContinuousTimeMode", t);
  return last_event_changed_states_;
}

void Instance::do_step(double t, double dt) {
  TUNER_FMU_CALL(fmu_->functions().do_step(component_, t, dt, fmi2::kTrue), "fmi2DoStep", t);
}

#undef TUNER_FMU_CALL

}  // namespace tuner::fmu
