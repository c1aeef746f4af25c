#pragma once
// A hand-written, single-function simulation of the paper scenario: cart-pendulum (33),
// DTSMC with z' neglected, PDPRL (13), standard super-twisting observer, d = 0.2 sin t,
// RK4 with u held over Ts, the same metrics as the library. It is the yardstick of
// `smctune bench` (ratio library / tight loop) and is checked against the library in
// tests/cli/tight_loop_test.cpp, so both compute the same thing.
namespace smctune::bench {

struct TightLoopParams {
  double Ts = 1e-3, horizon = 10.0;
  int substeps = 1;
  double g = 9.8, L = 0.5, m1 = 0.05, m2 = 1.0;
  double k = 2, k1 = 2, k2 = 6, eps1 = 5, eps2 = 5, alpha1 = 0.3, alpha2 = 1.7, beta1 = 1.6, beta2 = 0.4;
  double lambda1 = 5, lambda2 = 0.8, gamma1 = 1.05, gamma2 = 1.05, p = 0.6, phi_s = 3.0;
  double obs_a = 0.6, obs_b = 1.0;
  double amplitude = 0.2, omega = 1.0;
  double x1_0 = -1.0471975511965976;
};

struct TightLoopResult {
  double x[4];
  double chattering_tv;
  double effort;
  long steps;
};

TightLoopResult tight_loop_simulate(const TightLoopParams& p);

}  // namespace smctune::bench
