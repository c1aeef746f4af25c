#include "sim/rig_settings.hpp"

#include <string>

namespace smctune {

bool RigSettings::ideal() const { return *this == RigSettings{}; }
namespace {

// >= 0 (or > 0) and finite: a finite value is refused by its ">= 0" text, inf by "finite".
Validation at_least_zero(const std::string& key, double v) { return first_violation(rule_finite(key, v), rule_at_least_zero(key, v)); }
Validation positive(const std::string& key, double v) { return first_violation(rule_finite(key, v), rule_positive(key, v)); }

Validation channel(const std::string& prefix, const ChannelSensing& c) {
  return first_violation(at_least_zero(prefix + "_resolution", c.resolution), at_least_zero(prefix + "_noise_std", c.noise_std),
                         rule_finite(prefix + "_bias", c.bias));
}

}  // namespace

Validation RigSettings::Validate() const {
  const MeasurementSettings& m = measurement;
  const ActuationSettings& a = actuation;
  // rate_limit: +inf is "none" (a study file writes 0 for it).
  return first_violation(channel("x1", m.x1), channel("x3", m.x3),
                         rule_integer_between("delay_samples", m.delay_samples, 0, max_delay_samples),
                         rule_positive("rate_limit", a.rate_limit), at_least_zero("dead_zone", a.dead_zone),
                         at_least_zero("lag_tau", a.lag_tau), at_least_zero("viscous_friction", a.viscous_friction),
                         at_least_zero("coulomb_friction", a.coulomb_friction), at_least_zero("static_friction", a.static_friction),
                         positive("stick_velocity", a.stick_velocity));
}

}  // namespace smctune
