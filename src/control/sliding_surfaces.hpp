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

#include "util/lane_math.hpp"
#include "util/rule_violation.hpp"

#include "model/affine_plant.hpp"
#include "util/lane_math.hpp"

namespace smctune {

/// G: the parameters' type, double (shared by every lane), or a batch (one candidate's
/// surfaces per lane, sim/controller_dispatch.hpp with_lane_controller).
template <class G = double>
struct BasicSurfaceParams {
  G lambda1 = 5.0;  // s1 slope (units of x2 per |x1|^gamma1)
  G lambda2 = 0.8;  // s2 slope
  G gamma1 = 1.05;  // terminal power of s1, (1, 2); not in the paper (studies/paper-pendulum.toml)
  G gamma2 = 1.05;  // terminal power of s2, (1, 2); not in the paper
  G p = 0.6;        // amplitude of z (rad), (0, 1); not in the paper
  G phi_s = 3.0;    // boundary layer of s2 (units of x4), > 0; not in the paper

  /// The first broken rule: lambda1, lambda2 > 0; 1 < gamma1, gamma2 < 2; 0 < p < 1;
  /// phi_s > 0 (G = double; sliding_surfaces.cpp).
  Validation Validate() const;
};
using SurfaceParams = BasicSurfaceParams<double>;
template <>
Validation SurfaceParams::Validate() const;

/// The surfaces and factors at one state; T = double, or a batch (one state per lane).
template <class T>
struct BasicSurfaceValues {
  T s1, s2, z;
  T c;   // lambda1 gamma1 |x1 - z|^(gamma1 - 1)
  T q;   // dz/ds2
  T g2;  // drift of s2' (0 unless computed)
};
using SurfaceValues = BasicSurfaceValues<double>;

/// Evaluates (5)-(8) and the derivative factors at state x. f2 is the plant's drift of
/// x4' (used only for g2). Value branches are selects (util/lane_math.hpp), so a batch
/// evaluates W states with the same lines, with shared (G = double) or per-lane (G = T)
/// parameters: a lane's bits are the same either way.
template <bool with_s2_drift, class T, class G>
inline BasicSurfaceValues<T> evaluate_surfaces(const BasicSurfaceParams<G>& sp, const PlantState<T>& x, const T& f2) {
  using std::abs;
  using std::copysign;
  const T zero(0.0);
  BasicSurfaceValues<T> v;  // every field set below (not value-initialised: 6 vectors per sample)
  const T ax3 = abs(x[2]);
  const T pow_x3 = select(ax3 > zero, T(PowersOf<T>(ax3)(sp.gamma2)), zero);
  v.s2 = sp.lambda2 * copysign(pow_x3, x[2]) + x[3];
  const T ratio = v.s2 / sp.phi_s;
  const auto in_layer = abs(ratio) < T(1.0);
  v.z = select(in_layer, T(sp.p * ratio), T(copysign(T(sp.p), ratio)));
  v.q = select(in_layer, T(sp.p / sp.phi_s), zero);
  const T e = x[0] - v.z;
  const T ae = abs(e);
  // |e|^gamma1 and |e|^(gamma1-1) from one pow: |e|^(gamma1-1) = |e|^gamma1 / |e|.
  const auto e_nonzero = ae > zero;
  const T pow_e = select(e_nonzero, T(PowersOf<T>(ae)(sp.gamma1)), zero);
  v.s1 = sp.lambda1 * copysign(pow_e, e) + x[1];
  v.c = select(e_nonzero, T(sp.lambda1 * sp.gamma1 * (pow_e / ae)), zero);
  if constexpr (with_s2_drift) {
    const T pow_x3_m1 = select(ax3 > zero, T(pow_x3 / ax3), zero);
    v.g2 = sp.lambda2 * sp.gamma2 * pow_x3_m1 * x[3] + f2;
  } else {
    v.g2 = zero;
  }
  return v;
}

}  // namespace smctune
