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
//
// The discrete controller (control/controller_implementation.hpp) advances any observer
// by one explicit Euler step per sample: euler_step(o, y, m, dx, Ts) = y + Ts o.derivative(y, m, dx).
#include <array>
#include <cmath>
#include <cstddef>
#include <string_view>

#include "util/lane_math.hpp"
#include "util/rule_violation.hpp"

namespace smctune {

enum class ObserverKind { none, standard, printed };

std::string_view to_string(ObserverKind kind);

/// G: the gains' type, double (shared by every lane), or a batch (one candidate's gains
/// per lane, sim/controller_dispatch.hpp with_lane_controller).
template <class G = double>
struct BasicObserverGains {
  G obs_a = 0.6;  // a: gain of the square-root term (sqrt(rad/s)/s)
  G obs_b = 1.0;  // b: gain of the integral (sign) term (rad/s^3)

  /// The first broken rule: obs_a, obs_b > 0 (G = double).
  Validation Validate() const { return first_violation(rule_positive("obs_a", obs_a), rule_positive("obs_b", obs_b)); }
};
using ObserverGains = BasicObserverGains<double>;

// The estimate and derivative are templates over the lane type T (double, or a batch
// with one scenario per lane; util/lane_math.hpp); the gains are shared by every lane
// (G = double) or per lane (G = T), the same bits per lane either way.

struct NoObserver {
  static constexpr std::size_t dim = 0;
  static constexpr ObserverKind kind = ObserverKind::none;
  template <class T>
  std::array<T, 0> initial_state(const T&) const { return {}; }
  template <class T>
  T estimate(const std::array<T, 0>&, const T&) const { return T(0.0); }
  template <class T>
  std::array<T, 0> derivative(const std::array<T, 0>&, const T&, const T&) const { return {}; }
};

template <class G = double>
struct BasicSuperTwistingObserver {
  static constexpr std::size_t dim = 2;
  static constexpr ObserverKind kind = ObserverKind::standard;
  BasicObserverGains<G> gains;

  template <class T>
  std::array<T, 2> initial_state(const T& x2_0) const { return {x2_0, T(0.0)}; }
  template <class T>
  T estimate(const std::array<T, 2>& y, const T& x2) const {
    using std::abs;
    using std::copysign;
    using std::sqrt;
    const T e = x2 - y[0];
    return gains.obs_a * copysign(sqrt(abs(e)), e) + y[1];
  }
  template <class T>
  std::array<T, 2> derivative(const std::array<T, 2>& y, const T& x2, const T& known) const {
    using std::abs;
    using std::copysign;
    using std::sqrt;
    const T e = x2 - y[0];
    const T d_hat = gains.obs_a * copysign(sqrt(abs(e)), e) + y[1];
    return {known + d_hat, gains.obs_b * sign_of(e)};
  }
};

template <class G = double>
struct BasicPrintedSuperTwistingObserver {
  static constexpr std::size_t dim = 3;
  static constexpr ObserverKind kind = ObserverKind::printed;
  BasicObserverGains<G> gains;

  template <class T>
  std::array<T, 3> initial_state(const T& x2_0) const { return {x2_0, T(0.0), T(0.0)}; }
  template <class T>
  T estimate(const std::array<T, 3>& y, const T&) const { return y[1]; }
  template <class T>
  std::array<T, 3> derivative(const std::array<T, 3>& y, const T& x2, const T& known) const {
    using std::abs;
    using std::copysign;
    using std::sqrt;
    const T e = x2 - y[0];
    return {known + y[1], gains.obs_a * copysign(sqrt(abs(e)), e) - y[2], negated(gains.obs_b) * sign_of(e)};
  }
};

using SuperTwistingObserver = BasicSuperTwistingObserver<double>;
using PrintedSuperTwistingObserver = BasicPrintedSuperTwistingObserver<double>;

/// y_k+1 = y_k + Ts y'(y_k, m_k, dx_k): the observer of the discrete controller over one
/// sample period Ts (s), component by component in that order of operations (the exported
/// C controller writes the same expressions, so both give the same bits).
template <class O, class T>
std::array<T, O::dim> euler_step(const O& observer, const std::array<T, O::dim>& y, const T& m, const T& dx,
                                 double Ts) {
  const std::array<T, O::dim> dy = observer.derivative(y, m, dx);
  std::array<T, O::dim> next;
  for (std::size_t i = 0; i < O::dim; ++i) next[i] = y[i] + Ts * dy[i];
  return next;
}

}  // namespace smctune
