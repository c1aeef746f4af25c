#pragma once
// Disturbance observers for the lumped disturbance d of (25), as explicit state that
// the simulator integrates together with the plant (no hidden state). Concept table
// (O an observer, y its state, m the measured x2, dx = f1 + b1 u the known part of x2'):
//
//   O::dim                      -> size_t   number of observer states
//   o.initial_state(x2_0)       -> array    state at t = 0 (estimate d_hat = 0)
//   o.estimate(y, m)            -> double   d_hat, the value the controller subtracts
//   o.derivative(y, m, dx)      -> array    y'
//
// NoObserver:        d_hat = 0.
// SuperTwistingObserver (standard, default; docs/corrections.md): y = (x2_hat, w),
//   e = x2 - x2_hat,  d_hat = a |e|^(1/2) sgn e + w,  w' = b sgn e,  x2_hat' = dx + d_hat.
//   Error dynamics e' = d - d_hat are the super-twisting algorithm, which converges in
//   finite time when b exceeds the bound D on |d'| and a is large enough.
// PrintedSuperTwistingObserver ("printed", (26) taken literally): y = (x2_hat, d_hat, eps),
//   x2_hat' = dx + d_hat,  d_hat' = a |e|^(1/2) sgn e - eps,  eps' = -b sgn e.
//   The extra integrator makes the error dynamics third order; for a = 0.6, b = 1 and
//   d = 0.2 sin t they do not converge (shown in tests and in the reproduction study).
#include <array>
#include <cmath>
#include <cstddef>
#include <string_view>

namespace smctune {

enum class ObserverKind { none, standard, printed };

std::string_view to_string(ObserverKind kind);

struct ObserverGains {
  double obs_a = 0.6;  // a: gain of the square-root term (sqrt(rad/s)/s)
  double obs_b = 1.0;  // b: gain of the integral (sign) term (rad/s^3)
};

inline double sign_of(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

struct NoObserver {
  static constexpr std::size_t dim = 0;
  static constexpr ObserverKind kind = ObserverKind::none;
  std::array<double, 0> initial_state(double) const { return {}; }
  double estimate(const std::array<double, 0>&, double) const { return 0.0; }
  std::array<double, 0> derivative(const std::array<double, 0>&, double, double) const { return {}; }
};

struct SuperTwistingObserver {
  static constexpr std::size_t dim = 2;
  static constexpr ObserverKind kind = ObserverKind::standard;
  ObserverGains gains;

  std::array<double, 2> initial_state(double x2_0) const { return {x2_0, 0.0}; }
  double estimate(const std::array<double, 2>& y, double x2) const {
    const double e = x2 - y[0];
    return gains.obs_a * std::copysign(std::sqrt(std::abs(e)), e) + y[1];
  }
  std::array<double, 2> derivative(const std::array<double, 2>& y, double x2, double known) const {
    const double e = x2 - y[0];
    const double d_hat = gains.obs_a * std::copysign(std::sqrt(std::abs(e)), e) + y[1];
    return {known + d_hat, gains.obs_b * sign_of(e)};
  }
};

struct PrintedSuperTwistingObserver {
  static constexpr std::size_t dim = 3;
  static constexpr ObserverKind kind = ObserverKind::printed;
  ObserverGains gains;

  std::array<double, 3> initial_state(double x2_0) const { return {x2_0, 0.0, 0.0}; }
  double estimate(const std::array<double, 3>& y, double) const { return y[1]; }
  std::array<double, 3> derivative(const std::array<double, 3>& y, double x2, double known) const {
    const double e = x2 - y[0];
    return {known + y[1], gains.obs_a * std::copysign(std::sqrt(std::abs(e)), e) - y[2],
            -gains.obs_b * sign_of(e)};
  }
};

}  // namespace smctune
