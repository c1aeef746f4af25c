#pragma once
// The [fit] settings of a study (`smctune fit`). Every key is optional:
//
//   [fit]
//   s0_min = 1e-3            # log grid of s0 for the exact curve and the model fits
//   s0_max = 1e6
//   points = 91              # grid points (>= 8)
//   simulated_points = 10    # s0 values (log-spaced, same range) also run by rk4 (>= 2)
//   robust = false           # Cauchy loss on the relative residual of the T(s0) fits
//   robust_scale = 0.02      # relative residual where the loss bends (> 0)
//   surrogate_train = 300    # gain sets the T_inf surrogate is fitted on (>= 10)
//   surrogate_holdout = 200  # held-out gain sets it is judged on (>= 10)
//   surrogate_seed = 1       # default: the study's seed
//   gain_min = 0.5           # k, k1, k2 log-uniform in [gain_min, gain_max]
//   gain_max = 20.0
//   alpha1_min = 0.1         # alpha1 uniform, alpha2 = 2 - alpha1
//   alpha1_max = 0.9
//   beta2_min = 0.1          # beta2 uniform, beta1 = 2 - beta2
//   beta2_max = 0.9
//   split_min = 0.1          # eps1 / (k + k1 + k2) uniform, eps2 the rest
//   split_max = 0.9
//   closed_loop = true       # measure s1's reaching time in the study's closed loop
//   scenario_set = ""        # the [scenarios] set to run (default: the study's default)
//
// Failure behaviour: Validate() names the broken rule (key, rule, value); study/ refuses
// the file with "file:line:col: key 'fit.points': rule 8 <= points <= 100000, got 3".
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "fit/gain_surrogate.hpp"
#include "fit/reaching_time_model.hpp"
#include "util/rule_violation.hpp"

namespace smctune {

struct FitSettings {
  double s0_min = 1e-3;
  double s0_max = 1e6;
  std::size_t points = 91;
  std::size_t simulated_points = 10;
  ReachingTimeFitOptions model;
  std::size_t surrogate_train = 300;
  std::size_t surrogate_holdout = 200;
  std::optional<std::uint64_t> surrogate_seed;  // nullopt: the study's seed
  GainSamplingRanges ranges;
  bool closed_loop = true;
  std::string scenario_set;

  /// Every rule of the header comment; keys as in [fit] (e.g. "points").
  Validation Validate() const;
};

}  // namespace smctune
