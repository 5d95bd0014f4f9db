/* The two-wheeled self-balancing robot (docs/plant.md), the same equations as the native twsb
   plant written again in C: s = [x, x_dot, theta, theta_dot], input Va, no disturbance force. */
#include <math.h>

#define N_STATES 4
#define N_PARAMS 12
#define MODEL_GUID "{5e1f7a43-2b6d-4c0e-8f3a-twsb00000001}"
#include "fmu_frame.c"

enum { MP, MW, KE, KM, L, R, RW, G, IW, MPAY, Y, Z };

static void model_defaults(double* p) {
  p[MP] = 6.0; p[MW] = 0.3; p[KE] = 0.0458; p[KM] = 0.0458; p[L] = 0.2; p[R] = 2.49;
  p[RW] = 0.077; p[G] = 9.81; p[IW] = 0.0017; p[MPAY] = 0.0; p[Y] = 0.0; p[Z] = 0.4;
}

static int model_derivative(const double* p, double t, const double* s, double u, double* ds) {
  (void)t;
  const double q = p[Y] * p[L];
  const double m = p[MP] + p[MPAY];
  const double lg = (p[MP] * p[L] + p[MPAY] * q) / m;
  const double ig = p[MP] * (2.0 * p[L]) * (2.0 * p[L]) / 12.0 + p[MP] * (lg - p[L]) * (lg - p[L]) +
                    p[MPAY] * (q - lg) * (q - lg);
  const double a11 = 2.0 * p[MW] + 2.0 * p[IW] / (p[RW] * p[RW]) + m;
  const double a22 = ig + m * lg * lg;
  const double torque = 2.0 * p[KM] / p[R];
  /* The motors' voltage minus their back-EMF; torque on the wheels, reaction on the body. */
  const double drive = u - p[KE] / p[RW] * s[1];
  const double st = sin(s[2]), ct = cos(s[2]);
  const double rhs_x = torque / p[RW] * drive + m * lg * s[3] * s[3] * st;
  const double rhs_theta = -(torque * drive) + m * p[G] * lg * st;
  const double coupling = m * lg * ct;
  const double det = a11 * a22 - coupling * coupling;
  ds[0] = s[1];
  ds[1] = (rhs_x * a22 - coupling * rhs_theta) / det;
  ds[2] = s[3];
  ds[3] = (a11 * rhs_theta - coupling * rhs_x) / det;
  return 0;
}
