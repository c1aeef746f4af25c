#pragma once
// A controller implemented outside the library, driven by the library's closed loop in
// place of its own (software in the loop: the C controller `smctune export` writes,
// compiled by the user's compiler and loaded by `smctune sil`; docs/export.md).
//
// At every sample n the loop (sim/closed_loop.hpp) computes its own controller's u_n (for
// the surfaces and d_hat its metrics record) and then applies command(n, seen) instead.
// `seen` is what the rig's sensors give at sample n: seen[0], seen[2] the measured
// positions x1, x3 (quantised, noisy, delayed as the study's rig says), seen[1], seen[3]
// the velocities as the library's estimator gives them (the true sampled ones when the
// controller has no estimator). n = 0, 1, ... in order; an implementation resets itself
// at n = 0. Not thread-safe: one instance per simulation.
#include "model/affine_plant.hpp"

namespace smctune {

class ExternalController {
 public:
  virtual ~ExternalController() = default;
  /// The command u_n (units of u) held over [t_n, t_n + Ts).
  virtual double command(long n, const PlantState<double>& seen) = 0;
};

}  // namespace smctune
