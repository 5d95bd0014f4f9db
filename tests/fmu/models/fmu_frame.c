/* A minimal FMI 2.0 FMU around one model (model.h), both interfaces: Model Exchange (the master
   integrates model_derivative) and Co-Simulation (fmi2DoStep integrates it with the explicit
   midpoint rule, a second-order method, so a master sees a step-size error of its own). Included
   by each model's source after it defines N_STATES, N_PARAMS and MODEL_GUID.
   With FAIL_INSTANTIATE defined, fmi2Instantiate logs why and returns NULL. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2_exporter.h"
#include "model.h"

#define VR_INPUT (2 * N_STATES)
#define VR_PARAM0 (2 * N_STATES + 1)
#define N_VARS (2 * N_STATES + 1 + N_PARAMS)

typedef struct {
  fmi2CallbackFunctions cb;
  char name[64];
  double t;
  double x[N_STATES];
  double u;
  double p[N_PARAMS];
} Instance;

static fmi2Status fail(Instance* m, const char* why) {
  if (m->cb.logger) m->cb.logger(m->cb.componentEnvironment, m->name, fmi2Error, "error", "%s", why);
  return fmi2Error;
}

FMI2_EXPORT const char* fmi2GetTypesPlatform(void) { return "default"; }
FMI2_EXPORT const char* fmi2GetVersion(void) { return "2.0"; }

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid,
                                          fmi2String resources,
                                          const fmi2CallbackFunctions* cb, fmi2Boolean visible,
                                          fmi2Boolean logging) {
  (void)type; (void)resources; (void)visible; (void)logging;
  if (cb == NULL) return NULL;
#ifdef FAIL_INSTANTIATE
  if (cb->logger) cb->logger(cb->componentEnvironment, name, fmi2Error, "error",
                             "this FMU refuses every instance (%s)", "FAIL_INSTANTIATE");
  return NULL;
#endif
  if (guid == NULL || strcmp(guid, MODEL_GUID) != 0) {
    if (cb->logger) cb->logger(cb->componentEnvironment, name, fmi2Error, "error",
                               "wrong GUID '%s'", guid ? guid : "");
    return NULL;
  }
  Instance* m = (Instance*)calloc(1, sizeof(Instance));
  if (m == NULL) return NULL;
  m->cb = *cb;
  snprintf(m->name, sizeof m->name, "%s", name ? name : "");
  model_defaults(m->p);
  return m;
}

FMI2_EXPORT void fmi2FreeInstance(fmi2Component c) { free(c); }
FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n,
                                           const fmi2String cat[]) {
  (void)c; (void)on; (void)n; (void)cat;
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol,
                                           fmi2Real start, fmi2Boolean stop_defined,
                                           fmi2Real stop) {
  (void)tol_defined; (void)tol; (void)stop_defined; (void)stop;
  ((Instance*)c)->t = start;
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c) {
  Instance* m = (Instance*)c;
  memset(m->x, 0, sizeof m->x);
  m->t = 0.0;
  m->u = 0.0;
  model_defaults(m->p);
  return fmi2OK;
}

static double* variable(Instance* m, fmi2ValueReference vr, double* scratch) {
  if (vr < N_STATES) return &m->x[vr];
  if (vr < 2 * N_STATES) {
    double dx[N_STATES];
    if (model_derivative(m->p, m->t, m->x, m->u, dx) != 0) return NULL;
    *scratch = dx[vr - N_STATES];
    return scratch;
  }
  if (vr == VR_INPUT) return &m->u;
  if (vr < N_VARS) return &m->p[vr - VR_PARAM0];
  return NULL;
}

FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                   fmi2Real value[]) {
  Instance* m = (Instance*)c;
  for (size_t i = 0; i < n; ++i) {
    double scratch;
    const double* v = variable(m, vr[i], &scratch);
    if (v == NULL) return fail(m, "fmi2GetReal: no such variable, or the model failed");
    value[i] = *v;
  }
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                   const fmi2Real value[]) {
  Instance* m = (Instance*)c;
  for (size_t i = 0; i < n; ++i) {
    if (vr[i] >= N_STATES && vr[i] < 2 * N_STATES) return fail(m, "a derivative cannot be set");
    double scratch;
    double* v = variable(m, vr[i], &scratch);
    if (v == NULL) return fail(m, "fmi2SetReal: no such variable");
    *v = value[i];
  }
  return fmi2OK;
}

/* Model Exchange. */
FMI2_EXPORT fmi2Status fmi2EnterEventMode(fmi2Component c) { (void)c; return fmi2OK; }
FMI2_EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* info) {
  (void)c;
  memset(info, 0, sizeof *info);
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { (void)c; return fmi2OK; }
FMI2_EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean no_set,
                                                   fmi2Boolean* enter, fmi2Boolean* terminate) {
  (void)c; (void)no_set;
  *enter = fmi2False;
  *terminate = fmi2False;
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) {
  ((Instance*)c)->t = t;
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t n) {
  Instance* m = (Instance*)c;
  if (n != N_STATES) return fail(m, "fmi2SetContinuousStates: wrong number of states");
  memcpy(m->x, x, sizeof m->x);
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
  Instance* m = (Instance*)c;
  if (n != N_STATES) return fail(m, "fmi2GetContinuousStates: wrong number of states");
  memcpy(x, m->x, sizeof m->x);
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t n) {
  Instance* m = (Instance*)c;
  if (n != N_STATES) return fail(m, "fmi2GetDerivatives: wrong number of states");
  if (model_derivative(m->p, m->t, m->x, m->u, dx) != 0) return fail(m, "the model failed");
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t n) {
  (void)c; (void)z;
  return n == 0 ? fmi2OK : fmi2Error;
}
FMI2_EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
  (void)c;
  for (size_t i = 0; i < n; ++i) x[i] = 1.0;
  return fmi2OK;
}

/* Co-Simulation: one explicit midpoint step per communication step. */
FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_set) {
  (void)no_set;
  Instance* m = (Instance*)c;
  double k1[N_STATES], mid[N_STATES], k2[N_STATES];
  if (model_derivative(m->p, t, m->x, m->u, k1) != 0) return fail(m, "the model failed");
  for (int i = 0; i < N_STATES; ++i) mid[i] = m->x[i] + 0.5 * h * k1[i];
  if (model_derivative(m->p, t + 0.5 * h, mid, m->u, k2) != 0) return fail(m, "the model failed");
  for (int i = 0; i < N_STATES; ++i) m->x[i] += h * k2[i];
  m->t = t + h;
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }
