#pragma once
// The controller parameters a tuner may search or fix, by their docs/parameters.md names, and
// access to them inside a ControllerSpec: the reaching-law gains (k, k1, k2, eps1, eps2,
// alpha1, alpha2, beta1, beta2, r, r1), the surfaces (5)-(8) (lambda1, lambda2, gamma1,
// gamma2, p, phi_s), the observer (26) (obs_a, obs_b) and the velocity estimator of a rig
// (velocity_tau, levant_lambda0, levant_lambda1, levant_L1, levant_L3). Their admissible ranges are the
// study parser's rules (real_parameter_rule_violation), not restated here.
#include <span>
#include <string_view>
#include <vector>

#include "sim/simulation.hpp"

namespace smctune {

/// Every tunable controller parameter, in docs/parameters.md order.
std::span<const std::string_view> tunable_controller_parameters();

bool is_tunable_controller_parameter(std::string_view name);

/// The field `name` of `spec`. Throws std::invalid_argument for an unknown name.
double& controller_parameter(ControllerSpec& spec, std::string_view name);
double controller_parameter(const ControllerSpec& spec, std::string_view name);

/// The keys that make `to`'s velocity estimator estimate differently from `from`'s:
/// "velocity" when the kinds differ, else the keys their kind reads
/// (control/velocity_estimator_keys.hpp) whose values differ (exactly). Empty: the same
/// estimator, whatever the keys it ignores hold.
std::vector<std::string_view> changed_velocity_estimator_keys(const ControllerSpec& from, const ControllerSpec& to);

}  // namespace smctune
