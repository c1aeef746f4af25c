#pragma once
// The [reach] settings of a study: the 1-D reaching-time cases of `smctune reach` (the
// paper's Fig. 4: s' = -R(s) from s0 = 1, 5, 50 for each of the study's laws).
//
//   [reach]
//   s0 = [1.0, 5.0, 50.0]   # initial sliding variables (finite; sign irrelevant, R odd)
//   eta = 1e-3              # rk4 step / local time scale |s|/R(|s|), in (0, 0.1]
//   h_max = 1e-2            # largest rk4 step [s], > 0
//   threshold = 1e-12       # stop once |s| < threshold, > 0
//
// Failure behaviour: Validate() names the broken rule; study/ refuses the file with
// "file:line:col: key 'reach.eta': rule 0 < eta <= 0.1, got 2".
#include <vector>

#include "sim/reaching_time.hpp"
#include "util/rule_violation.hpp"

namespace smctune {

struct ReachSettings {
  std::vector<double> s0 = {1.0, 5.0, 50.0};
  ReachingSimulationOptions simulation;

  /// Keys: s0, eta, h_max, threshold.
  Validation Validate() const;
};

}  // namespace smctune
