#pragma once
// One controller sample of a closed-loop run, as fed to every objective accumulator:
// taken at the sample instants t_n = n Ts (n = 0..N), before u_n is applied over
// [t_n, t_n + Ts). Units: SI, angles in rad.
#include <array>

namespace smctune {

struct Sample {
  double t;                  // time (s)
  std::array<double, 4> x;   // plant state [x1, x2, x3, x4]
  double u;                  // control held over the next sample period
  double s1, s2, z;          // sliding variables (5), (6) and intermediate signal (7)
  double d;                  // true lumped disturbance d(t) of (25)
  double d_hat;              // observer estimate (0 without observer)
};

}  // namespace smctune
