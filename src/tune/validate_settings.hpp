#pragma once
// The [validate] settings of a study: the uncertainty box `smctune validate` searches for
// the worst case of every requirement (docs/validate.md), and its budgets.
//
//   [validate]
//   x1_deg = [-60.0, 60.0]          # initial pendulum angle (deg), lo < hi
//   m1_relative = 0.2               # true m1 in nominal (1 -+ r), 0 <= r < 1
//   L_relative = 0.2                # true L likewise
//   sine_amplitude = [0.0, 0.3]     # d = A sin(w t + phi) (rad/s^2), 0 <= lo <= hi
//   sine_omega = [0.5, 3.0]         # w (rad/s), 0 < lo <= hi
//   sine_phase = [0.0, 6.283185307179586]   # phi (rad)
//   step_value = [-0.3, 0.3]        # a step of this value (rad/s^2) ...
//   step_time = 2.0                 # ... at this time (s), >= 0
//   delay_samples = [0, 2]          # the rig's measurement delay (samples), integers in [0, 32]
//   samples = 1000                  # Monte Carlo sample (each with its own noise stream), >= 1
//   max_evaluations = 300           # search budget per requirement and gain set, >= 0
//   seed = 1                        # the sample's draws (SplitMix64), >= 0
//   run_after_tune = false          # `smctune tune` validates its result when true
//
// A range with lo = hi fixes the coordinate (it leaves the search). Failure behaviour:
// Validate() names the broken rule; study/ refuses with file:line:col.
#include <array>
#include <cstdint>
#include <numbers>

#include "util/rule_violation.hpp"

namespace smctune {

struct ValidateSettings {
  std::array<double, 2> x1_deg = {-60.0, 60.0};
  double m1_relative = 0.2;
  double L_relative = 0.2;
  std::array<double, 2> sine_amplitude = {0.0, 0.3};
  std::array<double, 2> sine_omega = {0.5, 3.0};
  std::array<double, 2> sine_phase = {0.0, 2.0 * std::numbers::pi};
  std::array<double, 2> step_value = {-0.3, 0.3};
  double step_time = 2.0;
  std::array<int, 2> delay_samples = {0, 0};
  int samples = 1000;
  int max_evaluations = 300;
  std::uint64_t seed = 1;
  bool run_after_tune = false;

  /// Keys: x1_deg, m1_relative, L_relative, sine_amplitude, sine_omega, sine_phase,
  /// step_value, step_time, delay_samples, samples, max_evaluations.
  Validation Validate() const;
};

}  // namespace smctune
