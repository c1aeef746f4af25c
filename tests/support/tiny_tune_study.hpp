#pragma once
// The tuning study of the tune CLI tests (tune_cli_test, tune_requirements_cli_test): 2
// scenarios of 3 s for the search, a 2-draw random held-out set, a 4-dimensional search;
// `stages` are the [[tune.stage]] tables appended to it.
#include <string>

#include "support/paper_controller_section.hpp"

namespace smctune::test {

inline std::string tiny_study(const std::string& stages) {
  return R"([study]
name = "tiny-tune"
seed = 4
[plant]
type = "cart_pendulum"
[initial]
x1_deg = -30.0
[simulation]
Ts = 1e-3
horizon = 3.0
)" + paper_controller_section() + R"([scenarios]
default = "small"
[scenarios.disturbances]
none = []
sine = [{ type = "sine", amplitude = 0.2, omega = 1.0 }]
[[scenarios.sets.small]]
x1_deg = [-30.0, 20.0]
disturbance = ["none", "sine"]
[[scenarios.sets.other]]
samples = 2
seed = 9
x1_deg = { uniform = [-40.0, 40.0] }
[objective.terms]
settling_time_x1 = { weight = 1.0, aggregate = "mean", scale = "baseline" }
chattering_tv = { weight = 0.5, aggregate = "mean", scale = "baseline" }
[tune]
scenario_set = "small"
heldout_set = "other"
[tune.free]
k2 = { lower = 1.0, upper = 20.0, log = true }
eps1_share = { lower = 0.1, upper = 0.9 }
beta2 = { lower = 0.2, upper = 0.9 }
lambda1 = { lower = 1.0, upper = 10.0, log = true }
)" + stages;
}

}  // namespace smctune::test
