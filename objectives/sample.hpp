#pragma once
// One controller sample of a closed-loop run, as fed to every objective accumulator:
// taken at the sample instants t_n = n Ts (n = 0..N), before u_n is applied over
// [t_n, t_n + Ts). Units: SI, angles in rad.
#include <array>

namespace smctune {

// T = double, or an xsimd batch holding one scenario per lane (the batch backend:
// every lane shares t, the sample instant).
template <class T>
struct BasicSample {
  double t;             // time (s)
  std::array<T, 4> x;   // plant state [x1, x2, x3, x4]
  T u;                  // control held over the next sample period
  T s1, s2, z;          // sliding variables (5), (6) and intermediate signal (7)
  T d;                  // true lumped disturbance d(t) of (25)
  T d_hat;              // observer estimate (0 without observer)
  T u_applied;          // force the actuator applies at t (a rig's chain; u in the ideal loop)
};
using Sample = BasicSample<double>;

}  // namespace smctune
