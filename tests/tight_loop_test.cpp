// The hand-written loop of tests/bench/tight_loop.cpp simulates the same model as the
// library, so `smctune bench` compares equal work.
#include <catch2/catch.hpp>

#include <numbers>

#include "sim/simulation.hpp"
#include "tight_loop.hpp"

using namespace smctune;

TEST_CASE("tight loop and library agree on the paper scenario", "[bench]") {
  for (double Ts : {1e-3, 5e-4}) {
    ClosedLoopSpec spec;
    spec.controller.law = LawKind::pdprl;
    spec.x0 = {-60.0 * std::numbers::pi / 180.0, 0.0, 0.0, 0.0};
    DisturbanceTerm sine;
    sine.kind = DisturbanceTerm::Kind::sine;
    sine.amplitude = 0.2;
    sine.omega = 1.0;
    spec.disturbance = Disturbance({sine});
    spec.options.Ts = Ts;
    spec.options.horizon = 3.0;
    const SimulationResult lib = simulate(spec);
    bench::TightLoopParams p;
    p.Ts = Ts;
    p.horizon = 3.0;
    const bench::TightLoopResult tight = bench::tight_loop_simulate(p);
    CHECK(lib.steps == tight.steps);
    for (int i = 0; i < 4; ++i) CHECK(lib.final_state[i] == Approx(tight.x[i]).margin(1e-9));
    CHECK(lib.metrics.chattering_tv == Approx(tight.chattering_tv).epsilon(1e-9));
    CHECK(lib.metrics.effort == Approx(tight.effort).epsilon(1e-9));
  }
}
