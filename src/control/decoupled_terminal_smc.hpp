#pragma once
// Decoupled terminal sliding-mode control (DTSMC) of form (1)-(4): the control that
// enforces s1' = -R(s1) for the reaching law R, the corrected (29) of docs/corrections.md:
//
//   s1' = c (x2 - z') + f1 + b1 u + d,           c = lambda1 gamma1 |x1 - z|^(gamma1-1)
//   neglect:  u = -[c x2 + f1 + d_hat + R(s1)] / b1
//   exact:    u = -[c x2 - c q g2 + f1 + d_hat + R(s1)] / (b1 - c q b2)
//
// (the printed (29) lacks the leading minus; (12) has it). In `exact` mode the loop
// through z' is ill-posed when the denominator loses b1's sign or comes within
// singular_tolerance |b1| of zero; compute() then reports `singular` and u = 0. An
// optional actuator limit clips u to [-u_max, u_max] (u_max = inf: none).
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "control/controller_implementation.hpp"
#include "control/reaching_law.hpp"
#include "control/sliding_surfaces.hpp"
#include "control/velocity_estimator.hpp"
#include "control/zdot_mode.hpp"
#include "model/affine_plant.hpp"
#include "util/lane_math.hpp"

namespace smctune {

/// The control of one sample; T = double, or a batch (one scenario per lane).
template <class T>
struct BasicControlOutput {
  T u;
  BasicSurfaceValues<T> surfaces;
  MaskOf<T> singular;  // exact mode: the lane's denominator is ill-posed (u = 0 there)
};
using ControlOutput = BasicControlOutput<double>;

/// G: the gains' type. double: Law is a ReachingLaw, its gains and the surfaces shared by
/// every lane. A batch: the per-lane form (Law = Basic...Law<G>, one candidate's gains and
/// surfaces per lane; sim/controller_dispatch.hpp with_lane_controller); T is then G. A
/// lane's bits are the same either way (the velocity estimator's values too). u_max, the
/// estimator's kind and the implementation are shared by every lane in both.
template <class Law, ZdotMode Mode, class G = double>
  requires(!std::is_same_v<G, double> || ReachingLaw<Law>)
struct DecoupledTerminalSmc {
  static constexpr double singular_tolerance = 1e-6;

  BasicSurfaceParams<G> surfaces;
  Law law;
  double u_max = std::numeric_limits<double>::infinity();
  BasicVelocityEstimatorSettings<G> velocity;  // how x2, x4 are estimated from measured positions on a rig
  ControllerImplementation implementation = ControllerImplementation::continuous;  // the observer's update

  /// One copy for double and batches: states and plant terms per lane, gains shared or per lane (G).
  template <class T>
  BasicControlOutput<T> compute(const PlantState<T>& x, const AffineTerms<T>& terms, const T& d_hat) const {
    constexpr bool exact = Mode == ZdotMode::exact;
    BasicControlOutput<T> out{};
    out.surfaces = evaluate_surfaces<exact>(surfaces, x, terms.f2);
    const BasicSurfaceValues<T>& v = out.surfaces;
    T numerator = v.c * x[1] + terms.f1 + d_hat + law.rate(v.s1);
    T denominator = terms.b1;
    out.singular = MaskOf<T>(false);
    if constexpr (exact) {
      const T cq = v.c * v.q;
      numerator -= cq * v.g2;
      denominator -= cq * terms.b2;
      // Well-posed iff denominator / b1 >= tolerance (same sign, away from zero).
      out.singular = !(denominator * terms.b1 >= singular_tolerance * terms.b1 * terms.b1);
    }
    out.u = select(out.singular, T(0.0), clamp_like_std(T(-numerator / denominator), -u_max, u_max));
    return out;
  }
};

}  // namespace smctune
