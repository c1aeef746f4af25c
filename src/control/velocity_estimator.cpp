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

template <>
Validation VelocityEstimatorSettings::Validate() const {
  return first_violation(rule_finite_positive("velocity_tau", tau), rule_finite_positive("levant_lambda0", levant_lambda0),
                         rule_finite_positive("levant_lambda1", levant_lambda1),
                         rule_finite_positive("levant_L1", levant_L1), rule_finite_positive("levant_L3", levant_L3));
}

}  // namespace smctune
