// The rig in the closed loop (sim/closed_loop.hpp with sim/sensor.hpp and
// sim/actuator.hpp), against independent computations:
//  - a rig whose every element is neutral runs the same arithmetic as the ideal loop
//    (bit for bit without an observer; with the super-twisting observer only its
//    zero-order hold differs);
//  - friction: the mechanical energy changes by the integral of the friction power the
//    model predicts (trapezoidal quadrature of the recorded samples), and a body at rest
//    under a net force below the breakaway limit does not move at all;
//  - encoders and a filtered difference give the chattering a rig has (several times
//    the ideal loop's total variation).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <numbers>

#include "control/decoupled_terminal_smc.hpp"
#include "model/overhead_crane.hpp"
#include "sim/closed_loop.hpp"
#include "sim/paper_scenario.hpp"
#include "sim/simulation.hpp"

using namespace smctune;

namespace {

// A controller that applies a constant u (tests of the plant side of the rig).
struct ConstantForce {
  double u = 0.0;
  template <class T>
  BasicControlOutput<T> compute(const PlantState<T>&, const AffineTerms<T>&, const T&) const {
    BasicControlOutput<T> out{};
    out.u = T(u);
    out.singular = false;
    return out;
  }
};

bool same_bits(const ClosedLoopMetrics& a, const ClosedLoopMetrics& b) {
  bool same = true;
  ClosedLoopMetrics copy = a;
  ClosedLoopMetrics::for_each_field(copy, b, [&](double& x, const double& y) {
    same = same && std::memcmp(&x, &y, sizeof(double)) == 0;
  });
  return same;
}

SimulationOptions crane_options(double horizon) {
  SimulationOptions o;
  o.Ts = 1e-3;
  o.horizon = horizon;
  o.record_every = 1;
  return o;
}

}  // namespace

TEST_CASE("rig: neutral elements reproduce the ideal loop", "[rig][closed_loop]") {
  ClosedLoopSpec ideal = paper_disturbed_scenario(1e-3);
  ideal.options.horizon = 4.0;
  ClosedLoopSpec neutral = ideal;
  neutral.options.rig.actuation.stick_velocity = 2e-4;  // not the default: the rig's path, no friction
  REQUIRE_FALSE(neutral.options.rig.ideal());
  SECTION("without an observer: the same bits") {
    ideal.controller.observer = neutral.controller.observer = ObserverKind::none;
    const SimulationResult a = simulate(ideal), b = simulate(neutral);
    CHECK(a.status == b.status);
    CHECK(std::memcmp(a.final_state.data(), b.final_state.data(), sizeof a.final_state) == 0);
    CHECK(same_bits(a.metrics, b.metrics));
    CHECK(a.metrics.chattering_energy == a.metrics.chattering_energy_applied);
  }
  SECTION("with the super-twisting observer: only the observer's sample-and-hold differs") {
    const SimulationResult a = simulate(ideal), b = simulate(neutral);
    REQUIRE(a.status == SimulationStatus::completed);
    REQUIRE(b.status == SimulationStatus::completed);
    CHECK(b.metrics.settling_time_x1 == Approx(a.metrics.settling_time_x1).margin(0.02));
    CHECK(b.metrics.overshoot_x1 == Approx(a.metrics.overshoot_x1).epsilon(0.02).margin(1e-3));
    // The sampled observer still tracks d = 0.2 sin t (its hold costs accuracy: measured
    // 0.016 against 0.0002 rad/s^2), within a tenth of the amplitude.
    CHECK(b.metrics.observer_rms_error < 0.02);
  }
}

TEST_CASE("rig: friction changes the energy by the integral of its power", "[rig][friction]") {
  const OverheadCrane crane;
  SimulationOptions o = crane_options(2.0);
  o.rig.actuation.viscous_friction = 2.0;  // N s/m
  o.rig.actuation.coulomb_friction = 1.0;  // N
  const PlantState<double> x0{0.3, 0.0, 0.0, 1.0};
  const SimulationResult r = simulate_closed_loop(crane, ConstantForce{0.0}, NoObserver{}, Disturbance{}, x0, o);
  REQUIRE(r.status == SimulationStatus::completed);
  REQUIRE(r.trajectory.size() > 1000);
  BasicActuator<double> model(o.rig.actuation, RigSettings(o.rig).breakaway_force(), o.Ts, 1);
  const auto power = [&](const Sample& s) {
    const AffineTerms<double> tm = crane.terms(s.x);
    return model.friction(s.x[3], tm.f2, tm.b2, 0.0).force * s.x[3];  // W: F_f x4
  };
  double predicted = 0.0;
  for (std::size_t i = 1; i < r.trajectory.size(); ++i)
    predicted += 0.5 * o.Ts * (power(r.trajectory[i - 1]) + power(r.trajectory[i]));
  const double dE = crane.energy(r.trajectory.back().x) - crane.energy(x0);
  CHECK(dE < -0.5);  // friction took a real share of the 3 J of kinetic energy
  CHECK(dE == Approx(predicted).epsilon(2e-3));
}

TEST_CASE("rig: a body at rest under a force below the breakaway limit stays put", "[rig][friction]") {
  const OverheadCrane crane;
  SimulationOptions o = crane_options(1.0);
  o.rig.actuation.coulomb_friction = 4.0;
  o.rig.actuation.static_friction = 5.0;
  const PlantState<double> x0{0.1, 0.0, 0.0, 0.0};  // the payload swings and pulls on the trolley
  const SimulationResult stuck = simulate_closed_loop(crane, ConstantForce{2.0}, NoObserver{}, Disturbance{}, x0, o);
  REQUIRE(stuck.status == SimulationStatus::completed);
  double max_abs_x3 = 0.0, max_abs_x1 = 0.0;
  for (const Sample& s : stuck.trajectory) {
    max_abs_x3 = std::max(max_abs_x3, std::abs(s.x[2]) + std::abs(s.x[3]));
    max_abs_x1 = std::max(max_abs_x1, std::abs(s.x[0]));
  }
  CHECK(max_abs_x3 == 0.0);  // exactly: x4' = 0 at every stage
  CHECK(max_abs_x1 > 0.09);  // while the payload swings
  // Above the limit the trolley moves.
  const SimulationResult moving = simulate_closed_loop(crane, ConstantForce{6.0}, NoObserver{}, Disturbance{}, x0, o);
  CHECK(std::abs(moving.final_state[2]) > 0.01);
}

TEST_CASE("rig: encoders and a filtered difference raise the chattering of the ideal loop", "[rig][closed_loop]") {
  ClosedLoopSpec ideal = paper_disturbed_scenario(1e-3);
  ideal.options.horizon = 5.0;
  ClosedLoopSpec rig = ideal;
  rig.options.rig.measurement.x1.resolution = 2.0 * std::numbers::pi / 4096.0;
  rig.options.rig.measurement.x3.resolution = 5e-5;
  rig.controller.velocity.kind = VelocityEstimate::filtered_difference;
  rig.controller.velocity.tau = 5e-3;
  const SimulationResult a = simulate(ideal), b = simulate(rig);
  REQUIRE(a.status == SimulationStatus::completed);
  REQUIRE(b.status == SimulationStatus::completed);
  CHECK(b.metrics.chattering_tv > 2.0 * a.metrics.chattering_tv);
  CHECK(b.metrics.settling_time_x1 < 5.0);  // and it still balances
}

TEST_CASE("rig: a lagging actuator applies a smoothed force", "[rig][actuator]") {
  ClosedLoopSpec spec = paper_disturbed_scenario(1e-3);
  spec.options.horizon = 3.0;
  spec.options.rig.actuation.lag_tau = 5e-3;
  const SimulationResult r = simulate(spec);
  REQUIRE(r.status == SimulationStatus::completed);
  // A first-order lag samples to a convex combination of its last output and input, so
  // its variation is at most the command's plus the initial rise from u_a(0) = 0.
  CHECK(r.metrics.chattering_tv_applied <= r.metrics.chattering_tv + r.metrics.max_abs_u);
  CHECK(r.metrics.chattering_tv_applied != r.metrics.chattering_tv);  // the lag is in the loop
  CHECK(r.metrics.max_abs_u_applied <= r.metrics.max_abs_u);
}
