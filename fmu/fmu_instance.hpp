#pragma once
// An unpacked FMU (its folder, description and loaded binary) and one instance of it.
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fmi2.hpp"
#include "model_description.hpp"
#include "temp_folder.hpp"

namespace tuner::fmu {

// The FMI functions of one interface (Model Exchange or Co-Simulation), looked up by name.
struct Functions {
  fmi2::Instantiate instantiate = nullptr;
  fmi2::FreeInstance free_instance = nullptr;
  fmi2::SetupExperiment setup_experiment = nullptr;
  fmi2::EnterInitializationMode enter_initialization_mode = nullptr;
  fmi2::ExitInitializationMode exit_initialization_mode = nullptr;
  fmi2::Terminate terminate = nullptr;
  fmi2::GetReal get_real = nullptr;
  fmi2::SetReal set_real = nullptr;
  // Model Exchange only.
  fmi2::EnterEventMode enter_event_mode = nullptr;
  fmi2::NewDiscreteStates new_discrete_states = nullptr;
  fmi2::EnterContinuousTimeMode enter_continuous_time_mode = nullptr;
  fmi2::CompletedIntegratorStep completed_integrator_step = nullptr;
  fmi2::SetTime set_time = nullptr;
  fmi2::SetContinuousStates set_continuous_states = nullptr;
  fmi2::GetDerivatives get_derivatives = nullptr;
  fmi2::GetEventIndicators get_event_indicators = nullptr;
  fmi2::GetContinuousStates get_continuous_states = nullptr;
  // Co-Simulation only.
  fmi2::DoStep do_step = nullptr;
};

// An FMU unpacked into a private folder (removed when the last user lets go) with the binary of
// the chosen interface loaded. The library stays loaded until the process exits (its code may
// have handed out pointers, atexit handlers), as plugins do.
class UnpackedFmu {
 public:
  // Unpacks `fmu`, reads its description and loads binaries/linux64/<modelIdentifier>.so of
  // the interface `type` (Model Exchange if the FMU has both and `type` is not given). Throws
  // UsageError naming `fmu` for what is wrong with the file, removing the folder.
  static std::shared_ptr<const UnpackedFmu> open(const std::filesystem::path& fmu,
                                                 std::optional<fmi2::Type> type);

  const std::filesystem::path& file() const { return file_; }
  const ModelDescription& description() const { return description_; }
  fmi2::Type type() const { return type_; }
  const Functions& functions() const { return functions_; }
  const std::string& resource_uri() const { return resource_uri_; }
  // "FMU 'path'": how messages name it.
  std::string where() const { return "FMU '" + file_.string() + "'"; }

 private:
  std::filesystem::path file_;
  std::unique_ptr<TempFolder> folder_;
  ModelDescription description_;
  fmi2::Type type_ = fmi2::kModelExchange;
  Functions functions_;
  std::string resource_uri_;
};

// One FMU instance, freed on destruction. Every call checks its status: fmi2Error, fmi2Fatal
// (or fmi2Discard where a step is refused) throws RunError naming the FMU, the function and the
// last message the FMU logged; a C++ exception out of the library becomes one too.
class Instance {
 public:
  // fmi2Instantiate, fmi2SetupExperiment at t = 0, the parameters set (before initialization),
  // `before_init` values set, and initialization entered and left; for Model Exchange the
  // initial event iteration and continuous-time mode too.
  Instance(std::shared_ptr<const UnpackedFmu> fmu, std::span<const fmi2::ValueReference> refs,
           std::span<const double> values);
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  void set_real(std::span<const fmi2::ValueReference> refs, std::span<const double> values);
  void get_real(std::span<const fmi2::ValueReference> refs, std::span<double> values);
  // Model Exchange.
  void set_time(double t);
  void set_states(std::span<const double> x);
  void get_states(std::span<double> x);
  void get_derivatives(std::span<double> dx);
  void get_event_indicators(std::span<double> z);
  // Whether the FMU asks for an event after the step, and throws if it asks to terminate.
  bool completed_integrator_step(double t);
  // The event iteration at t (fmi2EnterEventMode ... fmi2EnterContinuousTimeMode); returns
  // whether the continuous states changed. Throws if the FMU asks to terminate.
  bool handle_event(double t);
  // The time of the FMU's next time event, if it has one.
  std::optional<double> next_event_time() const { return next_event_; }
  // Co-Simulation.
  void do_step(double t, double dt);

  // Called by the logger callback (any thread that runs this instance).
  void log(int status, const char* category, const char* message);

 private:
  void check(int status, const char* function, double t = -1.0);
  void event_iteration(double t);

  std::shared_ptr<const UnpackedFmu> fmu_;
  fmi2::CallbackFunctions callbacks_{};
  fmi2::Component component_ = nullptr;
  std::string last_message_;
  std::optional<double> next_event_;
  bool last_event_changed_states_ = false;
};

}  // namespace tuner::fmu
