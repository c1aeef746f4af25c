#include "sim/rig_settings.hpp"

#include <string>

namespace smctune {

bool RigSettings::ideal() const { return *this == RigSettings{}; }

namespace {

Validation channel(const std::string& prefix, const ChannelSensing& c) {
  return first_violation(rule_finite_at_least_zero(prefix + "_resolution", c.resolution),
                         rule_finite_at_least_zero(prefix + "_noise_std", c.noise_std), rule_finite(prefix + "_bias", c.bias));
}

}  // namespace

Validation RigSettings::Validate() const {
  const MeasurementSettings& m = measurement;
  const ActuationSettings& a = actuation;
  // rate_limit: +inf is "none" (a study file writes 0 for it).
  return first_violation(channel("x1", m.x1), channel("x3", m.x3),
                         rule_integer_between("delay_samples", m.delay_samples, 0, max_delay_samples),
                         rule_positive("rate_limit", a.rate_limit), rule_finite_at_least_zero("dead_zone", a.dead_zone),
                         rule_finite_at_least_zero("lag_tau", a.lag_tau),
                         rule_finite_at_least_zero("viscous_friction", a.viscous_friction),
                         rule_finite_at_least_zero("coulomb_friction", a.coulomb_friction),
                         rule_finite_at_least_zero("static_friction", a.static_friction),
                         rule_finite_positive("stick_velocity", a.stick_velocity));
}

}  // namespace smctune
