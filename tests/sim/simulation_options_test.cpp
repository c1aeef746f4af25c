// SimulationOptions::Validate (sim/simulation_types.hpp): the defaults obey every rule and
// each violation names its [simulation] or [rig] key, in the struct's order.
#include <catch2/catch.hpp>

#include <limits>

#include "sim/simulation_types.hpp"

using namespace smctune;

TEST_CASE("simulation options: defaults obey the rules, each rule names its key", "[sim][rules]") {
  CHECK_FALSE(SimulationOptions{}.Validate());
  SimulationOptions o;
  o.Ts = 0.0;
  CHECK(o.Validate()->key == "Ts");
  o = {};
  o.record_every = -1;
  CHECK(o.Validate()->key == "trajectory_every");
  o = {};
  o.rig.measurement.x3.bias = std::numeric_limits<double>::infinity();
  CHECK(o.Validate()->key == "x3_bias");
  CHECK(o.Validate()->rule == "x3_bias finite");
}
