#include "control/reaching_gains.hpp"

namespace smctune {

template <>
Validation ReachingGains::Validate() const {
  return first_violation(rule_positive("k", k), rule_positive("k1", k1), rule_positive("k2", k2),
                         rule_positive("eps1", eps1), rule_positive("eps2", eps2), rule_between("alpha1", alpha1, 0.0, 1.0),
                         rule_greater_than("alpha2", alpha2, 1.0), rule_greater_than("beta1", beta1, 1.0),
                         rule_between("beta2", beta2, 0.0, 1.0), rule_greater_than("r", r, 1.0),
                         rule_between("r1", r1, 0.0, 1.0));
}

}  // namespace smctune
