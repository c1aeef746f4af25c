// The actuation chain of a rig (sim/actuator.hpp) against hand-computed sequences:
// computation delay, rate limit, dead zone, the lag's exact solution, and the three
// regimes of the stick-slip friction.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "sim/actuator.hpp"

using namespace smctune;

namespace {

std::vector<double> run(const ActuationSettings& a, const std::vector<double>& commands, double Ts = 0.1) {
  BasicActuator<double> act(a, 0.0, Ts, 1);
  std::vector<double> out;
  for (double u : commands) {
    act.command(u);
    out.push_back(act.applied_at(0));
    act.end_period();
  }
  return out;
}

}  // namespace

TEST_CASE("actuator: the ideal chain applies the command", "[actuator]") {
  CHECK(run({}, {1.0, -2.5, 3.0}) == std::vector<double>{1.0, -2.5, 3.0});
}

TEST_CASE("actuator: computation delay applies u_k-1 (0 first)", "[actuator]") {
  ActuationSettings a;
  a.computation_delay = true;
  CHECK(run(a, {1.0, -2.5, 3.0}) == std::vector<double>{0.0, 1.0, -2.5});
}

TEST_CASE("actuator: rate limit moves at most R Ts per sample from 0", "[actuator]") {
  ActuationSettings a;
  a.rate_limit = 10.0;  // 1 per sample at Ts = 0.1
  const auto out = run(a, {5.0, 5.0, 5.0, 5.0, 5.0, 5.0, -0.5});
  const std::vector<double> expected = {1.0, 2.0, 3.0, 4.0, 5.0, 5.0, 4.0};
  REQUIRE(out.size() == expected.size());
  for (std::size_t i = 0; i < out.size(); ++i) CHECK(out[i] == Approx(expected[i]).margin(1e-12));
}

TEST_CASE("actuator: dead zone removes delta from commands beyond it", "[actuator]") {
  ActuationSettings a;
  a.dead_zone = 1.0;
  CHECK(run(a, {0.5, -0.99, 2.0, -3.0}) == std::vector<double>{0.0, 0.0, 1.0, -2.0});
}

TEST_CASE("actuator: lag follows w + (u_a - w) exp(-s / tau) at every stage instant", "[actuator]") {
  ActuationSettings a;
  a.lag_tau = 0.02;
  const double Ts = 0.01;
  const int substeps = 4;
  BasicActuator<double> act(a, 0.0, Ts, substeps);
  act.command(2.0);
  const double h = Ts / substeps;
  for (int j = 0; j <= 2 * substeps; ++j)
    CHECK(act.applied_at(j) == Approx(2.0 * (1.0 - std::exp(-(j * h / 2) / 0.02))).epsilon(1e-14));
  act.end_period();
  act.command(0.0);  // decays from u_a(Ts)
  const double ua = 2.0 * (1.0 - std::exp(-Ts / 0.02));
  CHECK(act.applied_at(0) == Approx(ua).epsilon(1e-14));
  CHECK(act.applied_at(2 * substeps) == Approx(ua * std::exp(-Ts / 0.02)).epsilon(1e-14));
}

TEST_CASE("friction: slip opposes motion, stick holds below F_s, breakaway above", "[actuator]") {
  ActuationSettings a;
  a.viscous_friction = 0.5;
  a.coulomb_friction = 2.0;
  a.static_friction = 3.0;
  a.stick_velocity = 1e-3;
  RigSettings rig;
  rig.actuation = a;
  BasicActuator<double> act(a, rig.breakaway_force(), 1e-3, 1);
  REQUIRE(act.has_friction());
  // Slip: -F_c sgn v - c_v v.
  CHECK(act.friction(0.4, 1.0, 2.0, 5.0).force == Approx(-2.0 - 0.2));
  CHECK(act.friction(-0.4, 1.0, 2.0, 5.0).force == Approx(2.0 + 0.2));
  CHECK_FALSE(act.friction(0.4, 1.0, 2.0, 5.0).stuck);
  // At rest, f2 = 1, b2 = 2, u_a = 1: the force that keeps x4' = 0 is -(0.5 + 1) = -1.5.
  const auto hold = act.friction(0.0, 1.0, 2.0, 1.0);
  CHECK(hold.stuck);
  CHECK(hold.force == Approx(-1.5));
  CHECK(1.0 + 2.0 * (1.0 + hold.force) == Approx(0.0).margin(1e-15));  // x4' = f2 + b2 (u_a + F) = 0
  // At rest with a net force beyond F_s: breakaway, F_c against the net force.
  CHECK(act.friction(0.0, 1.0, 2.0, 4.0).force == Approx(-2.0));
  CHECK_FALSE(act.friction(0.0, 1.0, 2.0, 4.0).stuck);
  CHECK(act.friction(0.0, -1.0, 2.0, -4.0).force == Approx(2.0));
}
