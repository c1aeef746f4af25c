#include "control/velocity_estimator.hpp"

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
  // Each > 0 and finite (a finite value is refused by its "> 0" text; inf by "finite").
  const auto positive_finite = [](const char* key, double v) { return first_violation(rule_finite(key, v), rule_positive(key, v)); };
  return first_violation(positive_finite("velocity_tau", tau), positive_finite("levant_lambda0", levant_lambda0),
                         positive_finite("levant_lambda1", levant_lambda1), positive_finite("levant_L1", levant_L1),
                         positive_finite("levant_L3", levant_L3));
}

}  // namespace smctune
