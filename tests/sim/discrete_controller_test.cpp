// The discrete controller ([controller] implementation = "discrete"; sim/closed_loop.hpp,
// control/controller_implementation.hpp) against an independent recomputation:
//  - the d_hat the loop records at every sample is the super-twisting observer's estimate
//    advanced by one explicit Euler step per sample, recomputed here from the recorded
//    x2 and u and the plant's terms alone, bit for bit;
//  - the continuous default is untouched by the setting's existence (same bits as a spec
//    that never names it), and the discrete loop differs from it (the setting is used);
//  - as Ts -> 0 the discrete observer's trajectory approaches the continuous one.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "control/observer.hpp"
#include "model/cart_pendulum.hpp"
#include "sim/paper_scenario.hpp"
#include "sim/simulation.hpp"

using namespace smctune;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

ClosedLoopSpec paper_loop(double Ts, ControllerImplementation implementation) {
  ClosedLoopSpec spec = paper_disturbed_scenario(Ts);
  spec.options.horizon = 3.0;
  spec.options.record_every = 1;
  spec.controller.implementation = implementation;
  return spec;
}

}  // namespace

TEST_CASE("discrete controller: d_hat follows the observer's Euler recursion over the recorded samples",
          "[discrete]") {
  const ClosedLoopSpec spec = paper_loop(1e-3, ControllerImplementation::discrete);
  const SimulationResult r = simulate(spec);
  REQUIRE(r.status == SimulationStatus::completed);
  REQUIRE(r.trajectory.size() > 1000);
  const CartPendulum plant;  // the paper's plant, the model the controller assumes
  const double a = spec.controller.observer_gains.obs_a, b = spec.controller.observer_gains.obs_b;
  const double Ts = spec.options.Ts;
  // y = (x2_hat, w) from x2(0), w = 0; d_hat_n = a |e|^(1/2) sgn e + w_n, e = x2_n - x2_hat_n;
  // x2_hat += Ts (f1 + b1 u_n + d_hat_n), w += Ts b sgn e.
  double x2_hat = r.trajectory.front().x[1], w = 0.0;
  long mismatches = 0;
  for (const Sample& s : r.trajectory) {
    const double e = s.x[1] - x2_hat;
    const double d_hat = a * std::copysign(std::sqrt(std::abs(e)), e) + w;
    if (!same_bits(d_hat, s.d_hat)) ++mismatches;
    const AffineTerms<double> t = plant.terms(s.x);
    const double sign = e > 0.0 ? 1.0 : (e < 0.0 ? -1.0 : 0.0);
    x2_hat = x2_hat + Ts * (t.f1 + t.b1 * s.u + d_hat);
    w = w + Ts * (b * sign);
  }
  CHECK(mismatches == 0);
}

TEST_CASE("discrete controller: the continuous default is unchanged, the discrete one differs", "[discrete]") {
  ClosedLoopSpec never_named = paper_disturbed_scenario(1e-3);
  never_named.options.horizon = 3.0;
  const SimulationResult plain = simulate(never_named);
  const SimulationResult continuous = simulate(paper_loop(1e-3, ControllerImplementation::continuous));
  const SimulationResult discrete = simulate(paper_loop(1e-3, ControllerImplementation::discrete));
  for (int i = 0; i < 4; ++i) CHECK(same_bits(plain.final_state[i], continuous.final_state[i]));
  CHECK(same_bits(plain.metrics.chattering_energy, continuous.metrics.chattering_energy));
  CHECK_FALSE(same_bits(discrete.metrics.observer_rms_error, continuous.metrics.observer_rms_error));
}

TEST_CASE("discrete controller: its observer approaches the continuous one as Ts shrinks", "[discrete]") {
  // max_n |d_hat_discrete - d_hat_continuous| over the first second, at Ts and Ts/16 (the
  // square-root term makes the gap shrink like Ts^(1/2) rather than Ts: a factor 4 here).
  const auto gap = [](double Ts) {
    const SimulationResult c = simulate(paper_loop(Ts, ControllerImplementation::continuous));
    const SimulationResult d = simulate(paper_loop(Ts, ControllerImplementation::discrete));
    double m = 0.0;
    for (std::size_t i = 0; i < c.trajectory.size() && i < d.trajectory.size() && c.trajectory[i].t <= 1.0; ++i)
      m = std::max(m, std::abs(c.trajectory[i].d_hat - d.trajectory[i].d_hat));
    return m;
  };
  const double coarse = gap(4e-3), fine = gap(2.5e-4);
  INFO("max |d_hat gap| at Ts = 4 ms: " << coarse << ", at 0.25 ms: " << fine);
  CHECK(std::isfinite(coarse));
  CHECK(fine < 0.5 * coarse);
}
