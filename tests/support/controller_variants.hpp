#pragma once
// Controllers that differ in every tunable parameter (sim/controller_parameters.hpp), for
// the tests of lanes that run a controller each (sim/batch_simulation.hpp, the
// evaluator's lanes across candidates).
#include <cstddef>

#include "sim/simulation.hpp"

namespace smctune::test {

/// Variant l of `base`: each tunable parameter moved by its own amount, inside its
/// admissible range (docs/parameters.md), so that any two of variants 0 ... 15 (the widest
/// batch) differ in all of them.
inline ControllerSpec controller_variant(const ControllerSpec& base, std::size_t l) {
  ControllerSpec c = base;
  // 0.8 ... 1.325 and 0 ... 7.5, distinct for l = 0 ... 15 (the widest batch); l < 8 as before.
  const double f = 0.8 + 0.07 * static_cast<double>((l * 3) % 8) + 0.035 * static_cast<double>((l / 8) % 2);
  const double x = static_cast<double>(l % 8) + 0.5 * static_cast<double>((l / 8) % 2);
  ReachingGains& g = c.gains;
  g.k *= f, g.k1 *= 2.0 - f, g.k2 *= f, g.eps1 *= f, g.eps2 *= 2.0 - f;
  g.alpha1 = 0.2 + 0.05 * x, g.alpha2 = 1.3 + 0.06 * x, g.beta1 = 1.2 + 0.07 * x, g.beta2 = 0.2 + 0.06 * x;
  g.r = 1.5 + 0.1 * x, g.r1 = 0.3 + 0.05 * x;
  SurfaceParams& s = c.surfaces;
  s.lambda1 *= f, s.lambda2 *= 2.0 - f, s.gamma1 = 1.02 + 0.04 * x, s.gamma2 = 1.6 - 0.05 * x;
  s.p = 0.4 + 0.05 * x, s.phi_s *= f;
  c.observer_gains.obs_a *= f, c.observer_gains.obs_b *= 2.0 - f;
  VelocityEstimatorSettings& v = c.velocity;
  v.tau *= f, v.levant_lambda0 *= f, v.levant_lambda1 *= 2.0 - f, v.levant_L1 *= f, v.levant_L3 *= 2.0 - f;
  return c;
}

}  // namespace smctune::test
