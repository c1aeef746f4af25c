#pragma once
// Decoupled terminal sliding surfaces (5)-(8):
//
//   s2 = lambda2 |x3|^gamma2 sgn x3 + x4                         (6)
//   z  = p sat(s2 / phi_s)                                       (7)-(8)
//   s1 = lambda1 |x1 - z|^gamma1 sgn(x1 - z) + x2                (5)
//
// with lambda1, lambda2 > 0, 1 < gamma1, gamma2 < 2, 0 < p < 1, phi_s > 0. The paper
// gives lambda1 = 5, lambda2 = 0.8 and never gives gamma1, gamma2, p, phi_s.
// Also returned: the factors the control law needs,
//   c  = ds1/dx1 = lambda1 gamma1 |x1 - z|^(gamma1-1)            (9)
//   q  = dz/ds2  = p/phi_s inside the boundary layer |s2| < phi_s, else 0
//   g2 = s2' - b2 u = lambda2 gamma2 |x3|^(gamma2-1) x4 + f2
// (g2 only when `with_s2_drift`, since it costs a pow the neglect mode does not need).
#include <cmath>

#include "model/affine_plant.hpp"

namespace smctune {

struct SurfaceParams {
  double lambda1 = 5.0;  // s1 slope (units of x2 per |x1|^gamma1)
  double lambda2 = 0.8;  // s2 slope
  double gamma1 = 1.05;  // terminal power of s1, (1, 2); not in the paper (studies/paper-pendulum.toml)
  double gamma2 = 1.05;  // terminal power of s2, (1, 2); not in the paper
  double p = 0.6;        // amplitude of z (rad), (0, 1); not in the paper
  double phi_s = 3.0;    // boundary layer of s2 (units of x4), > 0; not in the paper
};

struct SurfaceValues {
  double s1, s2, z;
  double c;   // lambda1 gamma1 |x1 - z|^(gamma1 - 1)
  double q;   // dz/ds2
  double g2;  // drift of s2' (0 unless computed)
};

/// Evaluates (5)-(8) and the derivative factors at state x. f2 is the plant's drift of
/// x4' (used only for g2).
template <bool with_s2_drift>
inline SurfaceValues evaluate_surfaces(const SurfaceParams& sp, const PlantState<double>& x, double f2) {
  SurfaceValues v{};
  const double ax3 = std::abs(x[2]);
  const double pow_x3 = ax3 > 0.0 ? std::pow(ax3, sp.gamma2) : 0.0;
  v.s2 = sp.lambda2 * std::copysign(pow_x3, x[2]) + x[3];
  const double ratio = v.s2 / sp.phi_s;
  if (std::abs(ratio) < 1.0) {
    v.z = sp.p * ratio;
    v.q = sp.p / sp.phi_s;
  } else {
    v.z = std::copysign(sp.p, ratio);
    v.q = 0.0;
  }
  const double e = x[0] - v.z;
  const double ae = std::abs(e);
  // |e|^gamma1 and |e|^(gamma1-1) from one pow: |e|^(gamma1-1) = |e|^gamma1 / |e|.
  const double pow_e = ae > 0.0 ? std::pow(ae, sp.gamma1) : 0.0;
  v.s1 = sp.lambda1 * std::copysign(pow_e, e) + x[1];
  v.c = ae > 0.0 ? sp.lambda1 * sp.gamma1 * (pow_e / ae) : 0.0;
  if constexpr (with_s2_drift) {
    const double pow_x3_m1 = ax3 > 0.0 ? pow_x3 / ax3 : 0.0;
    v.g2 = sp.lambda2 * sp.gamma2 * pow_x3_m1 * x[3] + f2;
  }
  return v;
}

}  // namespace smctune
