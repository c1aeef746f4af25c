#pragma once
// Residuals of the constraints a tuned controller must honour (docs/model.md):
//
//   continuity  k + k1 + k2 - (eps1 + eps2)   = 0   (PDPRL continuous at |s| = 1, (13))
//   eps2        eps2                          > 0   (reported as its value)
//   fixed time  alpha1 + alpha2 - 2           = 0   and   beta1 + beta2 - 2 = 0
//
// The arithmetic is the study parser's (validate_study), so "exactly 0" here means the
// study file written from the tuned gains passes its continuity check with no slack.
#include "control/reaching_gains.hpp"

namespace smctune {

inline double continuity_residual(const ReachingGains& g) { return (g.k + g.k1 + g.k2) - (g.eps1 + g.eps2); }
inline double fixed_time_alpha_residual(const ReachingGains& g) { return g.alpha1 + g.alpha2 - 2.0; }
inline double fixed_time_beta_residual(const ReachingGains& g) { return g.beta1 + g.beta2 - 2.0; }

}  // namespace smctune
