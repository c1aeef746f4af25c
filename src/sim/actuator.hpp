#pragma once
// The actuation chain of a rig (sim/rig_settings.hpp, docs/model.md "The rig"): from the
// commanded u_k to the generalised force on the actuated coordinate x3 over
// [t_k, t_k + Ts), in the units and sense of u.
//
//   u~_k = u_k-1 if computation_delay (u_-1 = 0), else u_k
//   r_k  = r_k-1 + clamp(u~_k - r_k-1, -R Ts, R Ts)        rate limit R (inf: r_k = u~_k)
//   w_k  = r_k - clamp(r_k, -delta, delta)                   dead zone delta
//   u_a(t_k + s) = w_k + (u_a(t_k) - w_k) exp(-s / tau_a)    lag, the exact solution of
//                                                            tau_a u_a' = w_k - u_a
//                                                            (tau_a = 0: u_a = w_k); u_a(0) = 0
//   force = u_a + F_f
//
// Friction F_f on x3 (Karnopp's stick-slip model; v = x4, F_c Coulomb, c_v viscous, F_s
// breakaway >= F_c, v_s the rest band), evaluated at every RK4 stage from the true plant
// terms (f2, b2) of x4' = f2 + b2 (u_a + F_f):
//   |v| >= v_s:                 F_f = -F_c sgn v - c_v v                      (slip)
//   |v| <  v_s, |F_hold| <= F_s: F_f = F_hold = -(f2 / b2 + u_a)  so x4' = 0    (stick)
//   |v| <  v_s, |F_hold| >  F_s: F_f = F_c sgn F_hold - c_v v                 (breakaway)
// In slip the power of friction is F_f v = -F_c |v| - c_v v^2 <= 0; a cart at rest
// (v = 0) under a net force below F_s keeps v = 0 exactly (x4' = 0 at every stage). The
// model is discontinuous at |v| = v_s, where RK4 is first order; within the band a
// sticking body can drift at |v| < v_s (the rest band is the price of a model without
// events). b2 != 0 is assumed (form (1)-(4)).
//
// T = double or a batch; the settings are shared by the lanes. No allocation: the lag's
// factors exp(-j h / (2 tau_a)) at the RK4 stage instants are a table of 2 substeps + 1.
#include <array>
#include <cmath>
#include <limits>

#include "sim/rig_settings.hpp"
#include "util/lane_math.hpp"

namespace smctune {

template <class T>
class BasicActuator {
 public:
  /// substeps <= max_lag_substeps when lag_tau > 0 (the study refuses more).
  BasicActuator(const ActuationSettings& a, double breakaway_force, double Ts, int substeps)
      : a_(a),
        lag_(a.lag_tau > 0.0),
        rate_step_(a.rate_limit * Ts),
        breakaway_(breakaway_force),
        friction_(a.viscous_friction > 0.0 || a.coulomb_friction > 0.0 || breakaway_force > 0.0),
        last_half_step_(2 * substeps) {
    if (lag_) {
      const double half = 0.5 * Ts / substeps;
      for (int j = 0; j <= last_half_step_ && j < static_cast<int>(factor_.size()); ++j)
        factor_[static_cast<std::size_t>(j)] = std::exp(-(j * half) / a.lag_tau);
    }
  }

  bool has_friction() const { return friction_; }

  /// The command of sample k: sets the target w_k held over the period.
  void command(const T& u) {
    const T delayed = a_.computation_delay ? previous_ : u;
    previous_ = u;
    rate_ = std::isfinite(rate_step_) ? T(rate_ + clamp_like_std(T(delayed - rate_), -rate_step_, rate_step_)) : delayed;
    target_ = a_.dead_zone > 0.0 ? T(rate_ - clamp_like_std(rate_, -a_.dead_zone, a_.dead_zone)) : rate_;
  }

  /// u_a at t_k + j h / 2 (j = 0 .. 2 substeps: the RK4 stage instants of the period).
  T applied_at(int half_step) const {
    if (!lag_) return target_;
    return target_ + (lag_state_ - target_) * factor_[static_cast<std::size_t>(half_step)];
  }

  /// Moves the lag to the end of the period (u_a(t_k + Ts)).
  void end_period() {
    if (lag_) lag_state_ = applied_at(last_half_step_);
  }

  /// F_f of the header comment, and where it sticks (the caller then sets x4' = 0
  /// exactly: f2 + b2 (u_a + F_hold) is zero only to rounding).
  struct Friction {
    T force;
    MaskOf<T> stuck;
  };

  /// F_f at velocity v, plant terms f2, b2 and actuator force u_a.
  Friction friction(const T& v, const T& f2, const T& b2, const T& u_a) const {
    using std::abs;
    const T hold = -(f2 / b2 + u_a);
    const T slip = T(-a_.coulomb_friction) * sign_of(v) - a_.viscous_friction * v;
    const T breakaway = T(a_.coulomb_friction) * sign_of(hold) - a_.viscous_friction * v;
    const auto at_rest = abs(v) < T(a_.stick_velocity);
    const auto stuck = at_rest && abs(hold) <= T(breakaway_);
    return {select(stuck, hold, select(at_rest, breakaway, slip)), stuck};
  }

 private:
  ActuationSettings a_;
  bool lag_;
  double rate_step_;
  double breakaway_;
  bool friction_;
  int last_half_step_;
  std::array<double, 2 * max_lag_substeps + 1> factor_{};
  T previous_ = T(0.0), rate_ = T(0.0), target_ = T(0.0), lag_state_ = T(0.0);
};

}  // namespace smctune
