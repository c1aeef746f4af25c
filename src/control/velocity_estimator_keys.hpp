#pragma once
// Which of the velocity estimator's settings (control/velocity_estimator.hpp) an
// estimator actually reads, by its [rig] key: `filtered_difference` reads velocity_tau;
// `levant` reads levant_lambda0, levant_lambda1, levant_L1, levant_L3; `exact` and
// `difference` read none. A search may move a key its estimator ignores (a study frees
// velocity_tau and a --set makes the rig `levant`): such a move changes no simulation.
// (sim/controller_parameters.hpp compares two controllers' estimators by these keys.)
#include <string_view>
#include <vector>

#include "control/velocity_estimator.hpp"

namespace smctune {

/// The [rig] keys `kind` reads, in the order above.
std::vector<std::string_view> velocity_estimator_keys_read(VelocityEstimate kind);

}  // namespace smctune
