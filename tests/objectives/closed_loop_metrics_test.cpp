// Objectives of objectives/closed_loop_metrics.hpp against trajectories with known
// answers: first- and second-order responses (analytic settling time, rise time,
// overshoot, ISE / IAE / ITAE), a square wave (known total variation and Delta-u energy),
// sines above and below the high-pass cut-off (gain of the Butterworth prototype), and
// the streaming accumulator equal to the pure function over a recorded trajectory.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "objectives/objective_catalog.hpp"
#include "objectives/trajectory_metrics.hpp"
#include "sim/simulation.hpp"

using namespace smctune;

namespace {

struct Signals {
  std::function<double(double)> x1 = [](double) { return 0.0; };
  std::function<double(double)> x3 = [](double) { return 0.0; };
  std::function<double(long)> u = [](long) { return 0.0; };  // by sample index
  std::function<double(double)> s1 = [](double) { return 0.0; };
  std::function<double(double)> s2 = [](double) { return 0.0; };
  std::function<double(double)> observer_error = [](double) { return 0.0; };
};

std::vector<Sample> sampled(const Signals& sig, double Ts, double horizon) {
  std::vector<Sample> out;
  const long n = std::lround(horizon / Ts);
  for (long i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) * Ts;
    out.push_back(Sample{t, {sig.x1(t), 0.0, sig.x3(t), 0.0}, sig.u(i), sig.s1(t), sig.s2(t), 0.0, 0.0, 0.0});
    out.back().d_hat = -sig.observer_error(t);  // d - d_hat = observer_error
  }
  return out;
}

// Last t in [0, horizon] with |f(t)| >= level, by a fine scan and bisection.
double last_exit(const std::function<double(double)>& f, double level, double horizon) {
  const double dt = 1e-4;
  double t = horizon;
  while (t > 0.0 && std::abs(f(t)) < level) t -= dt;
  double lo = t, hi = t + dt;  // |f(lo)| >= level > |f(hi)|
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::abs(f(mid)) >= level ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

TEST_CASE("first-order response: settling, rise, overshoot and integrals", "[objectives]") {
  const double Ts = 1e-3, T = 10.0, tau = 0.5, x0 = 1.0;
  Signals sig;
  sig.x1 = [&](double t) { return x0 * std::exp(-t / tau); };
  const auto m = metrics_of_trajectory(sampled(sig, Ts, T), Ts, T, T / 2);
  // |x1| <= 0.02 x0  <=>  t >= tau ln 50; the first sample at or after that.
  CHECK(m.settling_time_x1 == Approx(tau * std::log(50.0)).margin(Ts));
  CHECK(m.settling_time_x1 >= tau * std::log(50.0));
  CHECK(m.rise_time_x1 == Approx(tau * std::log(9.0)).margin(Ts));  // 90 % -> 10 %
  CHECK(m.overshoot_x1 == 0.0);
  const double e = std::exp(-T / tau);
  CHECK(m.ise_x1 == Approx(x0 * x0 * tau / 2 * (1 - e * e)).epsilon(1e-5));
  CHECK(m.iae_x1 == Approx(x0 * tau * (1 - e)).epsilon(1e-5));
  CHECK(m.itae_x1 == Approx(x0 * tau * tau * (1 - e * (1 + T / tau))).epsilon(1e-5));
  CHECK(m.settling_time_x3 == 0.0);  // x3 = 0 is inside its band from the start
}

TEST_CASE("second-order response: overshoot exp(-zeta pi / sqrt(1 - zeta^2)), settling, ISE", "[objectives]") {
  const double Ts = 1e-3, T = 20.0, zeta = 0.3, omega = 4.0, x0 = -1.0;
  const double wd = omega * std::sqrt(1 - zeta * zeta);
  const std::function<double(double)> x = [=](double t) {
    return x0 * std::exp(-zeta * omega * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  };
  Signals sig;
  sig.x1 = x;
  sig.x3 = [&](double t) { return 0.2 * x(t); };  // the cart likewise, x3(0) = -0.2 m
  const auto m = metrics_of_trajectory(sampled(sig, Ts, T), Ts, T, T / 2);
  const double overshoot = std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta));
  // Absolute excursions past 0 (rad, m), not fractions of the initial offset.
  CHECK(m.overshoot_x1 == Approx(overshoot * std::abs(x0)).margin(1e-5));
  CHECK(m.overshoot_x3 == Approx(overshoot * 0.2).margin(1e-5));
  CHECK(m.peak_abs_x3 == Approx(0.2).margin(1e-12));  // |x3(0)| is the largest excursion
  CHECK(m.final_abs_x1 == Approx(std::abs(x(T))).margin(1e-12));
  CHECK(m.final_abs_x3 == Approx(0.2 * std::abs(x(T))).margin(1e-12));
  const double settle = last_exit(x, 0.02 * std::abs(x0), T);
  CHECK(m.settling_time_x1 == Approx(settle).margin(Ts));
  // Lyapunov: int_0^inf x^2 dt = x0^2 (1 + 4 zeta^2) / (4 zeta omega) for x'(0) = 0.
  CHECK(m.ise_x1 == Approx(x0 * x0 * (1 + 4 * zeta * zeta) / (4 * zeta * omega)).epsilon(1e-4));
}

TEST_CASE("overshoot of the cart from x3(0) = 0 is its largest excursion in metres", "[objectives]") {
  const double Ts = 1e-3, T = 5.0;
  Signals sig;
  sig.x3 = [](double t) { return 0.3 * std::sin(t) * std::exp(-t); };
  const auto m = metrics_of_trajectory(sampled(sig, Ts, T), Ts, T, T / 2);
  // Peak of sin t e^-t at t = pi/4.
  const double peak = 0.3 * std::sin(std::numbers::pi / 4) * std::exp(-std::numbers::pi / 4);
  CHECK(m.overshoot_x3 == Approx(peak).margin(1e-6));
  CHECK(m.peak_abs_x3 == m.overshoot_x3);
}

TEST_CASE("square wave: total variation, Delta-u energy and effort", "[objectives]") {
  const double Ts = 1e-3, T = 1.0, A = 2.0;
  Signals sig;
  sig.u = [=](long n) { return (n / 50) % 2 == 0 ? A : -A; };  // switches at n = 50, 100, ..., 1000
  const auto m = metrics_of_trajectory(sampled(sig, Ts, T), Ts, T, T / 2);
  const int switches = 19;  // u_1000 at the horizon is never applied: its switch does not count
  CHECK(m.chattering_tv == Approx(switches * 2 * A).epsilon(1e-12));
  CHECK(m.chattering_energy == Approx(switches * (2 * A) * (2 * A) / Ts).epsilon(1e-12));
  CHECK(m.effort == Approx(A * A * T).epsilon(1e-12));  // int_0^T u^2 dt of the held control
  CHECK(m.max_abs_u == A);
}

TEST_CASE("high-pass chattering energy: a sine above the cut-off passes, one below is stopped", "[objectives]") {
  const double Ts = 1e-3, T = 10.0, fc = 20.0;
  MetricSettings settings;
  settings.highpass_cutoff_hz = fc;
  // Steady-state energy of a unit sine through the filter: (T / 2) |H|^2, with the
  // digital Butterworth gain |H|^2 = W^4 / (1 + W^4), W = tan(pi f Ts) / tan(pi fc Ts).
  const auto expected = [&](double f) {
    const double W = std::tan(std::numbers::pi * f * Ts) / std::tan(std::numbers::pi * fc * Ts);
    return T / 2 * std::pow(W, 4) / (1 + std::pow(W, 4));
  };
  const auto energy = [&](double f, double horizon) {
    Signals sig;
    sig.u = [=](long n) { return std::sin(2 * std::numbers::pi * f * static_cast<double>(n) * Ts); };
    return metrics_of_trajectory(sampled(sig, Ts, horizon), Ts, horizon, horizon / 2, settings).chattering_hf_energy;
  };
  const double high = energy(100.0, T), low = energy(2.0, T);
  CHECK(high == Approx(expected(100.0)).epsilon(0.01));
  CHECK(high == Approx(T / 2).epsilon(0.02));  // nearly all of the sine's energy
  CHECK(low < 1e-3 * high);
  // Steady-state power (start-up transient removed by differencing two horizons).
  CHECK(energy(2.0, 2 * T) - low == Approx(expected(2.0)).epsilon(0.01));
  CHECK(energy(100.0, 2 * T) - high == Approx(expected(100.0)).epsilon(1e-3));
  // A constant control has no high-frequency energy (filter starts in its steady state).
  Signals constant;
  constant.u = [](long) { return 7.0; };
  CHECK(metrics_of_trajectory(sampled(constant, Ts, T), Ts, T, T / 2, settings).chattering_hf_energy < 1e-20);
}

TEST_CASE("reaching times, observer RMS error and steady-state error", "[objectives]") {
  const double Ts = 1e-3, T = 10.0;
  Signals sig;
  sig.s1 = [](double t) { return std::exp(-t); };
  const std::function<double(double)> s2 = [](double t) { return t * std::exp(-t); };  // s2(0) = 0, leaves, returns
  sig.s2 = s2;
  sig.observer_error = [](double t) { return t < 5.0 ? 3.0 : 0.1; };
  sig.x1 = [](double) { return -0.004; };
  sig.x3 = [](double t) { return 0.05 * std::sin(2 * std::numbers::pi * t); };
  const auto m = metrics_of_trajectory(sampled(sig, Ts, T), Ts, T, 5.0);
  CHECK(m.sustained_reaching_time_s1 == Approx(std::log(100.0)).margin(Ts));
  CHECK(m.first_reaching_time_s1 == m.sustained_reaching_time_s1);  // e^-t never comes back
  CHECK(m.sustained_reaching_time_s2 == Approx(last_exit(s2, 1e-2, T)).margin(Ts));
  CHECK(m.sustained_reaching_time_s2 > 6.0);  // not 0: s2 starts at 0 but is driven away
  CHECK(m.first_reaching_time_s2 == 0.0);     // ... but it is on the surface at t = 0
  CHECK(m.observer_rms_error == Approx(0.1).epsilon(1e-12));
  CHECK(m.steady_state_error_x1 == Approx(0.004).epsilon(1e-12));
  CHECK(m.steady_state_error_x3 == Approx(0.05 / std::sqrt(2.0)).epsilon(1e-3));  // one period in [9, 10]
}

TEST_CASE("a never-settling run reports the horizon", "[objectives]") {
  const double Ts = 1e-3, T = 2.0;
  Signals sig;
  sig.x1 = [](double t) { return std::cos(3 * t); };
  sig.s1 = [](double) { return 1.0; };
  const auto m = metrics_of_trajectory(sampled(sig, Ts, T), Ts, T, T / 2);
  CHECK(m.settling_time_x1 == T);
  CHECK(m.sustained_reaching_time_s1 == T);
  CHECK(m.first_reaching_time_s1 == T);
}

TEST_CASE("the closed loop's streaming metrics equal the pure function of its recorded trajectory", "[objectives]") {
  ClosedLoopSpec spec;
  spec.x0 = {-std::numbers::pi / 3, 0.0, 0.0, 0.0};
  DisturbanceTerm sine;
  sine.kind = DisturbanceTerm::Kind::sine;
  sine.amplitude = 0.2;
  spec.disturbance = Disturbance({sine});
  spec.options.horizon = 3.0;
  spec.options.record_every = 1;
  const SimulationResult r = simulate(spec);
  REQUIRE(r.status == SimulationStatus::completed);
  const auto m = metrics_of_trajectory(r.trajectory, spec.options.Ts, spec.options.horizon, spec.options.observer_window(),
                                       spec.options.metrics);
  const auto a = objective_values(r.metrics), b = objective_values(m);
  for (std::size_t i = 0; i < a.size(); ++i) {
    CAPTURE(i);
    CHECK(a[i] == b[i]);
  }
}
