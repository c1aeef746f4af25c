#include "sim/rig_settings.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace smctune {
namespace {

std::string text(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// x >= 0 and finite: the rule text when broken.
Validation non_negative(const std::string& key, double v, const std::string& unit) {
  if (v >= 0.0 && std::isfinite(v)) return std::nullopt;
  return RuleViolation{key, "0 <= " + key + " < inf (" + unit + ")", text(v)};
}

Validation positive(const std::string& key, double v, const std::string& unit) {
  if (v > 0.0 && std::isfinite(v)) return std::nullopt;
  return RuleViolation{key, "0 < " + key + " < inf (" + unit + ")", text(v)};
}

Validation channel(const std::string& prefix, const ChannelSensing& c) {
  if (auto v = non_negative(prefix + "_resolution", c.resolution, "rad or m")) return v;
  if (auto v = non_negative(prefix + "_noise_std", c.noise_std, "rad or m")) return v;
  if (!std::isfinite(c.bias)) return RuleViolation{prefix + "_bias", "finite " + prefix + "_bias", text(c.bias)};
  return std::nullopt;
}

}  // namespace

Validation RigSettings::Validate() const {
  const MeasurementSettings& m = measurement;
  if (auto v = channel("x1", m.x1)) return v;
  if (auto v = channel("x3", m.x3)) return v;
  if (m.delay_samples < 0 || m.delay_samples > max_delay_samples)
    return RuleViolation{"delay_samples", "0 <= delay_samples <= " + std::to_string(max_delay_samples),
                         std::to_string(m.delay_samples)};
  const ActuationSettings& a = actuation;
  if (!(a.rate_limit > 0.0)) return RuleViolation{"rate_limit", "rate_limit > 0 (u/s; inf: none)", text(a.rate_limit)};
  if (auto v = non_negative("dead_zone", a.dead_zone, "u")) return v;
  if (auto v = non_negative("lag_tau", a.lag_tau, "s")) return v;
  if (auto v = non_negative("viscous_friction", a.viscous_friction, "u s/m")) return v;
  if (auto v = non_negative("coulomb_friction", a.coulomb_friction, "u")) return v;
  if (auto v = non_negative("static_friction", a.static_friction, "u")) return v;
  if (auto v = positive("stick_velocity", a.stick_velocity, "m/s")) return v;
  return std::nullopt;
}

}  // namespace smctune
