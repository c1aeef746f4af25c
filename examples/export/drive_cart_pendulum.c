/* A cart-pendulum written from its Lagrangian in physical coordinates, independently of
 * smctune's model (form (33) of the paper), driving the controller `smctune export`
 * writes through its C API only (docs/export.md):
 *
 *   cart position X (m, positive right), force F on the cart (N), pendulum angle theta
 *   from upright (rad), a uniform rod of mass m and half-length L (inertia m L^2 / 3
 *   about its centre), cart mass M. With T and V of the rod and the cart:
 *     (M + m) X'' + m L cos(theta) theta'' - m L sin(theta) theta'^2 = F
 *     m L cos(theta) X'' + (4/3) m L^2 theta''  - m g L sin(theta)    = 0
 *   solved for (X'', theta'') at every RK4 stage (Cramer's rule).
 *
 * The rig: a 4096-count/rev angle encoder and a 0.05 mm cart encoder sampled every
 * SMCTUNE_TS, the force held between samples (zero-order hold), RK4 with 10 steps per
 * sample. The exported model's convention is x1 = theta, x3 = -X, u = -F (docs/model.md),
 * so the loop measures y = (theta, -X) and applies F = -u.
 *
 * Usage: drive_cart_pendulum [theta0_deg] [horizon_s]  (defaults 20, 10). Prints the
 * pendulum's settling time into a 1 deg band and the cart's final position; exit status 0
 * when the pendulum has settled before the horizon and stayed upright, 1 otherwise.
 * Build: cc -std=c99 -O2 drive_cart_pendulum.c smctune_controller.c -lm */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "smctune_controller.h"

static const double g = 9.8, L = 0.5, m = 0.05, M = 1.0;
static const double pi = 3.14159265358979323846;

/* q = (X, X', theta, theta'); dq/dt for the force F. */
static void derivative(const double q[4], double F, double dq[4]) {
  const double s = sin(q[2]), c = cos(q[2]);
  const double a11 = M + m, a12 = m * L * c, a21 = m * L * c, a22 = 4.0 / 3.0 * m * L * L;
  const double r1 = F + m * L * s * q[3] * q[3], r2 = m * g * L * s;
  const double det = a11 * a22 - a12 * a21;
  dq[0] = q[1];
  dq[1] = (r1 * a22 - a12 * r2) / det;
  dq[2] = q[3];
  dq[3] = (a11 * r2 - a21 * r1) / det;
}

static void rk4(double q[4], double F, double h) {
  double k1[4], k2[4], k3[4], k4[4], t[4];
  int i;
  derivative(q, F, k1);
  for (i = 0; i < 4; ++i) t[i] = q[i] + 0.5 * h * k1[i];
  derivative(t, F, k2);
  for (i = 0; i < 4; ++i) t[i] = q[i] + 0.5 * h * k2[i];
  derivative(t, F, k3);
  for (i = 0; i < 4; ++i) t[i] = q[i] + h * k3[i];
  derivative(t, F, k4);
  for (i = 0; i < 4; ++i) q[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

static double quantise(double v, double step) { return step * floor(v / step + 0.5); }

int main(int argc, char **argv) {
  const double theta0 = (argc > 1 ? atof(argv[1]) : 20.0) * pi / 180.0;
  const double horizon = argc > 2 ? atof(argv[2]) : 10.0;
  const double angle_step = 2.0 * pi / 4096.0, cart_step = 5e-5, band = pi / 180.0;
  const long samples = (long)(horizon / SMCTUNE_TS + 0.5);
  double q[4] = {0.0, 0.0, 0.0, 0.0};
  double settled_at = 0.0, peak_cart = 0.0;
  smctune_controller_state state;
  long k;
  int j, fell = 0;
  q[2] = theta0;
  for (k = 0; k <= samples; ++k) {
    double y[4] = {0.0, 0.0, 0.0, 0.0}, u;
#if SMCTUNE_MEASURED == 2
    y[0] = quantise(q[2], angle_step);
    y[1] = quantise(-q[0], cart_step);
#else
    y[0] = q[2];
    y[1] = q[3];
    y[2] = -q[0];
    y[3] = -q[1];
#endif
    if (k == 0) smctune_controller_reset(&state, y);
    u = smctune_controller_step(&state, y);
    if (fabs(q[2]) > band) settled_at = (k + 1) * SMCTUNE_TS;
    if (fabs(q[0]) > peak_cart) peak_cart = fabs(q[0]);
    if (!(fabs(q[2]) < 0.5 * pi)) {
      fell = 1;
      break;
    }
    for (j = 0; j < 10; ++j) rk4(q, -u, SMCTUNE_TS / 10.0);
  }
  printf("theta0 = %.1f deg: pendulum in its 1 deg band from t = %.3f s (horizon %.1f s), "
         "final theta = %.4f deg, cart final X = %.4f m, peak |X| = %.3f m%s\n",
         theta0 * 180.0 / pi, settled_at, horizon, q[2] * 180.0 / pi, q[0], peak_cart, fell ? ", FELL" : "");
  return !fell && settled_at < horizon - 1.0 ? 0 : 1;
}
