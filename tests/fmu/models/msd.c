/* A mass-spring-damper, m x'' = u - k x - c x', with a parameter that fails the model from a
   time on (t_fail), for the tests of an FMU that fails while running. */
#define N_STATES 2
#define N_PARAMS 4
#define MODEL_GUID "{7b0c1c9e-3f4a-4d8e-9a51-msd000000001}"
#include "fmu_frame.c"

static void model_defaults(double* p) {
  p[0] = 1.0;    /* m (kg) */
  p[1] = 4.0;    /* k (N/m) */
  p[2] = 0.4;    /* c (N s/m) */
  p[3] = 1e300;  /* t_fail (s) */
}

static int model_derivative(const double* p, double t, const double* x, double u, double* dx) {
  if (t >= p[3]) return 1;
  dx[0] = x[1];
  dx[1] = (u - p[1] * x[0] - p[2] * x[1]) / p[0];
  return 0;
}
