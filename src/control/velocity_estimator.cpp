#include "control/velocity_estimator.hpp"

#include <sstream>
#include <string>

namespace smctune {

std::string_view to_string(VelocityEstimate v) {
  switch (v) {
    case VelocityEstimate::exact: return "exact";
    case VelocityEstimate::difference: return "difference";
    case VelocityEstimate::filtered_difference: return "filtered_difference";
    case VelocityEstimate::levant: return "levant";
  }
  return "?";
}

Validation VelocityEstimatorSettings::Validate() const {
  const auto positive = [](const char* key, double v, const char* unit) -> Validation {
    if (v > 0.0 && std::isfinite(v)) return std::nullopt;
    std::ostringstream os;
    os.precision(17);
    os << v;
    return RuleViolation{key, std::string("0 < ") + key + " < inf (" + unit + ")", os.str()};
  };
  if (auto v = positive("velocity_tau", tau, "s")) return v;
  if (auto v = positive("levant_lambda0", levant_lambda0, "1")) return v;
  if (auto v = positive("levant_lambda1", levant_lambda1, "1")) return v;
  if (auto v = positive("levant_L1", levant_L1, "rad/s^2")) return v;
  if (auto v = positive("levant_L3", levant_L3, "m/s^2")) return v;
  return std::nullopt;
}

}  // namespace smctune
