#include "tune/validate_settings.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "sim/rig_settings.hpp"

namespace smctune {
namespace {

std::string text(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

std::string range_text(const std::array<double, 2>& r) { return "[" + text(r[0]) + ", " + text(r[1]) + "]"; }

Validation range(const char* key, const std::array<double, 2>& r, double lo, double hi, const char* rule) {
  if (std::isfinite(r[0]) && std::isfinite(r[1]) && r[0] <= r[1] && r[0] >= lo && r[1] <= hi) return std::nullopt;
  return RuleViolation{key, rule, range_text(r)};
}

}  // namespace

Validation ValidateSettings::Validate() const {
  if (auto v = range("x1_deg", x1_deg, -89.0, 89.0, "-89 <= lo <= hi <= 89 (deg)")) return v;
  if (!(m1_relative >= 0.0 && m1_relative < 1.0)) return RuleViolation{"m1_relative", "0 <= m1_relative < 1", text(m1_relative)};
  if (!(L_relative >= 0.0 && L_relative < 1.0)) return RuleViolation{"L_relative", "0 <= L_relative < 1", text(L_relative)};
  if (auto v = range("sine_amplitude", sine_amplitude, 0.0, 1e6, "0 <= lo <= hi (rad/s^2)")) return v;
  if (auto v = range("sine_omega", sine_omega, 1e-12, 1e6, "0 < lo <= hi (rad/s)")) return v;
  if (auto v = range("sine_phase", sine_phase, -1e3, 1e3, "lo <= hi, finite (rad)")) return v;
  if (auto v = range("step_value", step_value, -1e6, 1e6, "lo <= hi, finite (rad/s^2)")) return v;
  if (!(step_time >= 0.0 && std::isfinite(step_time))) return RuleViolation{"step_time", "step_time >= 0 (s)", text(step_time)};
  if (delay_samples[0] < 0 || delay_samples[1] > max_delay_samples || delay_samples[0] > delay_samples[1])
    return RuleViolation{"delay_samples", "0 <= lo <= hi <= " + std::to_string(max_delay_samples),
                         "[" + std::to_string(delay_samples[0]) + ", " + std::to_string(delay_samples[1]) + "]"};
  if (samples < 1 || samples > 1'000'000) return RuleViolation{"samples", "1 <= samples <= 1000000", std::to_string(samples)};
  if (max_evaluations < 0 || max_evaluations > 1'000'000)
    return RuleViolation{"max_evaluations", "0 <= max_evaluations <= 1000000", std::to_string(max_evaluations)};
  return std::nullopt;
}

}  // namespace smctune
