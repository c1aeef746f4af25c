// The hand-written loop of src/cli/tight_loop.cpp simulates the same model as the
// library, so `smctune bench` compares equal work.
#include <catch2/catch.hpp>

#include <numbers>

#include "sim/paper_scenario.hpp"
#include "tight_loop.hpp"

using namespace smctune;

TEST_CASE("tight loop and library agree on the paper scenario", "[bench]") {
  for (double Ts : {1e-3, 5e-4}) {
    ClosedLoopSpec spec = paper_disturbed_scenario(Ts);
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
