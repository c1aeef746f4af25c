#include "control/sliding_surfaces.hpp"

namespace smctune {

template <>
Validation SurfaceParams::Validate() const {
  return first_violation(rule_positive("lambda1", lambda1), rule_positive("lambda2", lambda2),
                         rule_between("gamma1", gamma1, 1.0, 2.0), rule_between("gamma2", gamma2, 1.0, 2.0),
                         rule_between("p", p, 0.0, 1.0), rule_positive("phi_s", phi_s));
}

}  // namespace smctune
