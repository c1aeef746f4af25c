#pragma once
// A tuning study small enough for end-to-end tests of `smctune tune` (2 scenarios, a
// 2 s horizon, a 4-dimensional search): a global stage of `global_evaluations`, then a
// local one of `local_evaluations` (none when 0).
#include <string>

#include "support/paper_controller_section.hpp"

namespace smctune::test {

inline std::string small_tune_study(int global_evaluations, int local_evaluations) {
  return R"([study]
name = "small-tune"
seed = 3
[plant]
type = "cart_pendulum"
[initial]
x1_deg = -30.0
[simulation]
Ts = 1e-3
horizon = 2.0
)" + paper_controller_section() + R"([scenarios]
default = "small"
[scenarios.disturbances]
none = []
sine = [{ type = "sine", amplitude = 0.2, omega = 1.0 }]
[[scenarios.sets.small]]
x1_deg = [-30.0, 20.0]
disturbance = ["none", "sine"]
[objective.terms]
settling_time_x1 = { weight = 1.0, aggregate = "mean", scale = "baseline" }
chattering_tv = { weight = 0.5, aggregate = "mean", scale = "baseline" }
[tune]
scenario_set = "small"
heldout_set = "small"
[tune.free]
k2 = { lower = 1.0, upper = 20.0, log = true }
eps1_share = { lower = 0.1, upper = 0.9 }
beta2 = { lower = 0.2, upper = 0.9 }
lambda1 = { lower = 1.0, upper = 10.0, log = true }
[[tune.stage]]
algorithm = "GN_CRS2_LM"
max_evaluations = )" + std::to_string(global_evaluations) + "\n" +
         (local_evaluations > 0
              ? "[[tune.stage]]\nalgorithm = \"LN_BOBYQA\"\nmax_evaluations = " + std::to_string(local_evaluations) + "\n"
              : std::string());
}

}  // namespace smctune::test
