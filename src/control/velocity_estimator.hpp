#pragma once
// Velocity from sampled positions: what a controller on a rig computes, since encoders
// measure positions only (docs/model.md, "The rig"). One channel; y_k the (quantised,
// delayed) position of sample k, Ts the sample period, v_k the estimate the controller
// and the observer use at sample k:
//
//   exact                v_k = the true velocity (sampled, delayed like y)
//   difference           v_k = (y_k - y_k-1) / Ts
//   filtered_difference  v_k = v_k-1 + a ((y_k - y_k-1) / Ts - v_k-1),  a = Ts / (tau + Ts):
//                        the backward difference through a first-order low-pass, the
//                        backward-Euler image of tau v' + v = y'. Transfer function
//                        V(z)/Y(z) = a (1 - z^-1) / (Ts (1 - (1 - a) z^-1)).
//   levant               Levant's robust exact differentiator (first order), explicit
//                        Euler at Ts, e = z0_k - y_k:
//                          z0_k+1 = z0_k + Ts (-lambda0 L^(1/2) |e|^(1/2) sgn e + z1_k)
//                          z1_k+1 = z1_k - Ts lambda1 L sgn e,      v_k = z1_k+1
//                        L a bound on |y''|; after a finite transient |v - y'| <= mu L Ts
//                        (Levant 1998, 2003; lambda0 = 1.5, lambda1 = 1.1 the usual gains).
//
// Start (reset with y_0): y_-1 = y_0, v_-1 = 0, z0 = y_0, z1 = 0 (the rig assumed at
// rest). T = double or a batch (one scenario per lane); settings are shared by the lanes
// (G = double) or per lane (G = T: one candidate's per lane, sim/controller_dispatch.hpp),
// the same bits per lane either way.
// No failure modes beyond the inputs': NaN in gives NaN out.
#include <cmath>
#include <string_view>

#include "util/lane_math.hpp"
#include "util/rule_violation.hpp"

namespace smctune {

enum class VelocityEstimate { exact, difference, filtered_difference, levant };

std::string_view to_string(VelocityEstimate v);

/// G: the values' type, double, or a batch (one candidate's per lane; the kind is shared).
template <class G = double>
struct BasicVelocityEstimatorSettings {
  VelocityEstimate kind = VelocityEstimate::exact;
  G tau = 5e-3;            // filtered_difference: low-pass time constant (s)
  G levant_lambda0 = 1.5;  // levant: gain of the square-root term (1)
  G levant_lambda1 = 1.1;  // levant: gain of the sign term (1)
  G levant_L1 = 50.0;      // levant: bound on |x1''| (rad/s^2)
  G levant_L3 = 20.0;      // levant: bound on |x3''| (m/s^2 or rad/s^2)
  bool operator==(const BasicVelocityEstimatorSettings&) const = default;  // G = double
  /// Keys: velocity_tau, levant_lambda0, levant_lambda1, levant_L1, levant_L3 (each > 0);
  /// G = double (velocity_estimator.cpp).
  Validation Validate() const;
};
using VelocityEstimatorSettings = BasicVelocityEstimatorSettings<double>;
template <>
Validation VelocityEstimatorSettings::Validate() const;

template <class T>
class BasicVelocityEstimator {
 public:
  /// L: the channel's bound on |y''| (levant only). G: double, or T (per-lane values).
  template <class G>
  BasicVelocityEstimator(VelocityEstimate kind, double Ts, const G& tau, const G& lambda0, const G& lambda1, const G& L)
      : kind_(kind), Ts_(Ts), inv_Ts_(1.0 / Ts), a_(T(Ts / (tau + Ts))), k0_(T(lambda0 * sqrt_of(L))), k1_(T(lambda1 * L)) {}

  void reset(const T& y0) {
    y_prev_ = y0;
    v_ = T(0.0);
    z0_ = y0;
    z1_ = T(0.0);
  }

  /// v_k from y_k (true_velocity: what `exact` returns).
  T update(const T& y, const T& true_velocity) {
    using std::abs;
    using std::copysign;
    using std::sqrt;
    switch (kind_) {
      case VelocityEstimate::exact: v_ = true_velocity; break;
      case VelocityEstimate::difference: v_ = (y - y_prev_) * inv_Ts_; break;
      case VelocityEstimate::filtered_difference: v_ = v_ + a_ * ((y - y_prev_) * inv_Ts_ - v_); break;
      case VelocityEstimate::levant: {
        const T e = z0_ - y;
        z0_ = z0_ + Ts_ * (negated(k0_) * copysign(sqrt(abs(e)), e) + z1_);
        z1_ = z1_ - Ts_ * k1_ * sign_of(e);
        v_ = z1_;
        break;
      }
    }
    y_prev_ = y;
    return v_;
  }

 private:
  template <class G>
  static G sqrt_of(const G& v) {
    using std::sqrt;  // correctly rounded for a double and a batch alike
    return sqrt(v);
  }

  VelocityEstimate kind_;
  double Ts_, inv_Ts_;
  T a_, k0_, k1_;
  T y_prev_{}, v_{}, z0_{}, z1_{};
};

}  // namespace smctune
