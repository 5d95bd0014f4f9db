#pragma once
// The part of the FMI 2.0 C interface the engine calls, written from the standard's text
// (Functional Mock-up Interface 2.0, sections 2.1.2-2.1.5, 3.2 and 4.2): the platform types, the
// callbacks the environment passes to fmi2Instantiate, the event information of Model Exchange,
// and the function types the engine looks up in an FMU's shared library by name.
#include <cstddef>

namespace tuner::fmu::fmi2 {

// fmi2TypesPlatform.h, the "default" platform.
using Component = void*;              // fmi2Component: an instance, opaque to the environment
using ComponentEnvironment = void*;   // fmi2ComponentEnvironment: handed back to the callbacks
using FmuState = void*;               // fmi2FMUstate
using ValueReference = unsigned int;  // fmi2ValueReference
using Real = double;                  // fmi2Real
using Integer = int;                  // fmi2Integer
using Boolean = int;                  // fmi2Boolean: fmi2True = 1, fmi2False = 0
using Char = char;                    // fmi2Char
using String = const Char*;           // fmi2String

inline constexpr Boolean kTrue = 1;
inline constexpr Boolean kFalse = 0;

enum Status : int { kOK = 0, kWarning = 1, kDiscard = 2, kError = 3, kFatal = 4, kPending = 5 };
enum Type : int { kModelExchange = 0, kCoSimulation = 1 };

extern "C" {
using CallbackLogger = void (*)(ComponentEnvironment, String instance_name, Status status,
                                String category, String message, ...);
using CallbackAllocateMemory = void* (*)(std::size_t nobj, std::size_t size);
using CallbackFreeMemory = void (*)(void* obj);
using StepFinished = void (*)(ComponentEnvironment, Status status);
}

// fmi2CallbackFunctions, in the standard's order.
struct CallbackFunctions {
  CallbackLogger logger;
  CallbackAllocateMemory allocate_memory;
  CallbackFreeMemory free_memory;
  StepFinished step_finished;
  ComponentEnvironment component_environment;
};

// fmi2EventInfo (Model Exchange), in the standard's order.
struct EventInfo {
  Boolean new_discrete_states_needed;
  Boolean terminate_simulation;
  Boolean nominals_of_continuous_states_changed;
  Boolean values_of_continuous_states_changed;
  Boolean next_event_time_defined;
  Real next_event_time;
};

extern "C" {
// Common to both kinds.
using GetVersion = const char* (*)();
using Instantiate = Component (*)(String instance_name, Type fmu_type, String guid,
                                  String resource_location, const CallbackFunctions* functions,
                                  Boolean visible, Boolean logging_on);
using FreeInstance = void (*)(Component);
using SetupExperiment = Status (*)(Component, Boolean tolerance_defined, Real tolerance,
                                   Real start_time, Boolean stop_time_defined, Real stop_time);
using EnterInitializationMode = Status (*)(Component);
using ExitInitializationMode = Status (*)(Component);
using Terminate = Status (*)(Component);
using GetReal = Status (*)(Component, const ValueReference vr[], std::size_t nvr, Real value[]);
using SetReal = Status (*)(Component, const ValueReference vr[], std::size_t nvr,
                           const Real value[]);
// Model Exchange.
using EnterEventMode = Status (*)(Component);
using NewDiscreteStates = Status (*)(Component, EventInfo* event_info);
using EnterContinuousTimeMode = Status (*)(Component);
using CompletedIntegratorStep = Status (*)(Component, Boolean no_set_fmu_state_prior,
                                           Boolean* enter_event_mode,
                                           Boolean* terminate_simulation);
using SetTime = Status (*)(Component, Real time);
using SetContinuousStates = Status (*)(Component, const Real x[], std::size_t nx);
using GetDerivatives = Status (*)(Component, Real derivatives[], std::size_t nx);
using GetEventIndicators = Status (*)(Component, Real indicators[], std::size_t ni);
using GetContinuousStates = Status (*)(Component, Real x[], std::size_t nx);
// Co-Simulation.
using DoStep = Status (*)(Component, Real current_communication_point, Real communication_step_size,
                          Boolean no_set_fmu_state_prior);
}

}  // namespace tuner::fmu::fmi2
