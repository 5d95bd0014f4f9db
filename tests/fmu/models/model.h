/* What a test model gives the FMU frame (fmu_frame.c). Value references: the states 0..N-1,
   their derivatives N..2N-1, the input 2N, the parameters 2N+1 ... 2N+P (modelDescription.xml of
   each model follows this layout). */
#ifndef TUNER_TEST_FMU_MODEL_H
#define TUNER_TEST_FMU_MODEL_H

/* N_STATES, N_PARAMS and MODEL_GUID come from the model's source, which includes the frame. */
static void model_defaults(double* p);
/* dx = f(t, x, u; p). Returns 0, or nonzero to fail the call (a model that cannot go on). */
static int model_derivative(const double* p, double t, const double* x, double u, double* dx);

#endif
