#pragma once
// Robustness curves of a tuning result (the tuning report's figure, docs/reports.md):
// the tuned and the baseline gains on one scenario set while one property of the rig is
// varied and the others keep the study's values:
//
//   encoder   counts per revolution N of the x1 encoder (Delta1 = 2 pi / N), the x3
//             resolution scaled with it (Delta3 = Delta3_study N_study / N; 0.05 mm at 4096)
//   noise     standard deviation sigma1 of white noise on x1 (deg), and sigma3 = 0.1 m x
//             sigma1 (rad) on x3 (a cart sensor about as noisy as the angle's at 0.1 m of arm)
//   delay     the measurement delay D (samples)
//
// Per point and gain set, the means over the set of chattering_energy, chattering_tv,
// settling_time_x1, overshoot_x1 and the failure count (failure-penalised values, as every
// evaluation). Deterministic (evaluations are). Typed out; report/ draws them.
#include <string>
#include <vector>

#include "evaluate/evaluation_inputs.hpp"

namespace smctune {

struct RobustnessPoint {
  std::string axis;      // "encoder" | "noise" | "delay"
  double value = 0.0;    // counts/rev, deg, samples
  double tuned[4] = {};  // chattering_energy, chattering_tv, settling_time_x1, overshoot_x1 (means)
  double baseline[4] = {};
  std::size_t tuned_failures = 0, baseline_failures = 0;
};

struct RobustnessCurves {
  std::string scenario_set;
  double Ts = 0.0;  // the chattering figures' sample period (s)
  std::vector<RobustnessPoint> points;
};

/// The metric names of RobustnessPoint::tuned / baseline, in order.
inline constexpr const char* robustness_metrics[4] = {"chattering_energy", "chattering_tv", "settling_time_x1",
                                                      "overshoot_x1"};

/// The curves on the set of `inputs` (its rig the study's): encoder N in {512, ..., 16384},
/// x1 noise in {0, 0.01, 0.02, 0.05, 0.1} deg, delay in {0, 1, 2, 3, 4} samples.
RobustnessCurves robustness_curves(const EvaluationInputs& inputs, const ControllerSpec& tuned,
                                   const ControllerSpec& baseline, LawKind law);

}  // namespace smctune
