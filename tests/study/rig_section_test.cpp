// [rig], [scenarios.rigs] and the `rig` scenario factor: values reach the simulator's
// settings, every refusal names file:line, key and rule, --set reaches every rig key.
#include <catch2/catch.hpp>

#include <numbers>
#include <string>

#include "scenario/scenario_set.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"
#include "support/study_text.hpp"

using namespace smctune;
using smctune::test::expect_refused;

namespace {

const std::string kBase = R"([study]
name = "rig"
[initial]
x1_deg = -30.0
)";

}  // namespace

TEST_CASE("rig section: keys set the sensors, the controller's estimator and the actuator", "[study][rig]") {
  const Study s = parse_study(kBase + R"([rig]
x1_counts_per_rev = 4096
x3_resolution = 5e-5
x1_noise_std = 1e-4
delay_samples = 2
velocity = "filtered_difference"
velocity_tau = 0.01
computation_delay = true
rate_limit = 500.0
dead_zone = 0.1
lag_tau = 0.002
coulomb_friction = 0.5
)",
                              "x.toml");
  const RigSettings& r = s.simulation.rig;
  CHECK(r.measurement.x1.resolution == Approx(2.0 * std::numbers::pi / 4096.0));
  CHECK(r.measurement.x3.resolution == 5e-5);
  CHECK(r.measurement.x1.noise_std == 1e-4);
  CHECK(r.measurement.delay_samples == 2);
  CHECK(s.controller.velocity.kind == VelocityEstimate::filtered_difference);
  CHECK(s.controller.velocity.tau == 0.01);
  CHECK(r.actuation.computation_delay);
  CHECK(r.actuation.rate_limit == 500.0);
  CHECK(r.actuation.dead_zone == 0.1);
  CHECK(r.actuation.lag_tau == 0.002);
  CHECK(r.actuation.coulomb_friction == 0.5);
  CHECK_FALSE(r.ideal());
  CHECK(parse_study(kBase, "x.toml").simulation.rig.ideal());
}

TEST_CASE("rig section: refusals name file:line, key and rule", "[study][rig][refusal]") {
  expect_refused(kBase + "[rig]\nx1_counts_per_rev = -1\n", "rig.x1_counts_per_rev", "0 <= x1_counts_per_rev",
                 "x1_counts_per_rev");
  expect_refused(kBase + "[rig]\nvelocity = \"magic\"\n", "rig.velocity", "one of {exact", "velocity");
  expect_refused(kBase + "[rig]\ndelay_samples = 33\n", "rig.delay_samples", "0 <= delay_samples <= 32", "delay_samples");
  expect_refused(kBase + "[rig]\nvelocity_tau = 0.0\n", "rig.velocity_tau", "velocity_tau > 0", "velocity_tau");
  expect_refused(kBase + "[rig]\nx1_counts_per_rev = 4096\nx1_resolution = 0.001\n", "rig.x1_counts_per_rev",
                 "x1_counts_per_rev or x1_resolution, not both", "x1_counts_per_rev");
  expect_refused(kBase + "[rig]\nwobble = 1\n", "rig.wobble", "unknown key in [rig]", "wobble");
  expect_refused(kBase + "[simulation]\nsubsteps = 65\n[rig]\nlag_tau = 0.001\n", "simulation.substeps",
                 "substeps <= 64 with an actuator lag", "lag_tau");
}

TEST_CASE("set overrides reach every rig key, then validate once", "[study][rig][set]") {
  Study s = parse_study(kBase, "x.toml");
  apply_overrides(s, {"x1_counts_per_rev=8000", "velocity=levant", "levant_L1=80", "delay_samples=1", "rate_limit=0"});
  CHECK(s.simulation.rig.measurement.x1.resolution == Approx(2.0 * std::numbers::pi / 8000.0));
  CHECK(s.controller.velocity.kind == VelocityEstimate::levant);
  CHECK(s.controller.velocity.levant_L1 == 80.0);
  CHECK(s.simulation.rig.measurement.delay_samples == 1);
  CHECK(s.simulation.rig.actuation.rate_limit == std::numeric_limits<double>::infinity());  // 0: none
  CHECK_THROWS_AS(apply_overrides(s, {"x3_noise_std=-1"}), StudyError);
}

TEST_CASE("named rigs are a scenario axis, with study and ideal built in", "[study][rig][scenarios]") {
  const Study s = parse_study(kBase + R"([rig]
x1_counts_per_rev = 4096
[scenarios.rigs.coarse]
x1_counts_per_rev = 512
delay_samples = 1
[[scenarios.sets.rigs]]
rig = ["study", "coarse", "ideal"]
)",
                              "x.toml");
  const ScenarioSet set = resolve_scenario_set(s, "rigs");
  REQUIRE(set.scenarios.size() == 3);
  CHECK(set.scenarios[0].rig == s.simulation.rig);
  CHECK(set.scenarios[1].rig.measurement.x1.resolution == Approx(2.0 * std::numbers::pi / 512.0));
  CHECK(set.scenarios[1].rig.measurement.delay_samples == 1);
  CHECK(set.scenarios[2].rig.ideal());
  CHECK(set.scenarios[0].measurement_stream != set.scenarios[1].measurement_stream);
  CHECK(scenarios_csv(set).find(",coarse\n") != std::string::npos);
  expect_refused(kBase + "[[scenarios.sets.a]]\nrig = [\"nowhere\"]\n", "scenarios.sets.a[0].rig", "a rig of [scenarios.rigs]",
                 "rig =");
  expect_refused(kBase + "[scenarios.rigs.x]\nvelocity = \"difference\"\n", "scenarios.rigs.x.velocity",
                 "the velocity estimator is the controller's", "velocity");
}
