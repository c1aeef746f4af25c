// Scenario sets of [scenarios]: grids, lists, relative uncertainty, products and zips,
// seeded random axes (reproducible, independent of anything but the seed), per-scenario
// noise streams, the shipped robust-pendulum set, and refusals with file:line, key, rule.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include "scenario/scenario_set.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"
#include "support/study_text.hpp"
#include "sim/plant_registry.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

using smctune::test::line_of;

namespace {

const std::string kBase = R"([study]
name = "t"
seed = 3
[plant]
type = "cart_pendulum"
L = 0.5
m1 = 0.05
[initial]
x1_deg = -60.0
[simulation]
horizon = 2.0
[controller]
laws = ["pdprl"]
gamma1 = 1.05
gamma2 = 1.05
p = 0.6
phi_s = 3.0
)";

void check_refused(const std::string& sections, const std::string& needle, const std::string& key,
                   const std::string& rule) {
  const std::string text = kBase + sections;
  try {
    (void)parse_study(text, "x.toml");
    FAIL("accepted: " << sections);
  } catch (const StudyError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK_THAT(what, Contains("x.toml:" + std::to_string(line_of(text, needle)) + ":"));
    CHECK_THAT(what, Contains("key '" + key));
    CHECK_THAT(what, Contains(rule));
  }
}

}  // namespace

TEST_CASE("a product of a grid, a zipped axis and a relative uncertainty", "[scenarios]") {
  const Study study = parse_study(kBase + R"(
[scenarios.disturbances]
none = []
sine = [{ type = "sine", amplitude = 0.2, omega = 1.0 }]
[[scenarios.sets.s]]
x1_deg = { from = -60.0, to = 60.0, step = 20.0, exclude = [0.0] }
[[scenarios.sets.s]]
disturbance = ["none", "sine"]
x2 = [0.0, 0.1]
[[scenarios.sets.s]]
m1 = { relative = 0.2 }
)", "x.toml");
  const ScenarioSet set = resolve_scenario_set(study);
  REQUIRE(set.name == "s");
  REQUIRE(set.scenarios.size() == 6 * 2 * 2);
  for (std::size_t i = 0; i < set.scenarios.size(); ++i) CHECK(set.scenarios[i].id == i);
  // First axis slowest, last fastest.
  const auto& s0 = set.scenarios[0];
  CHECK(s0.x0[0] == Approx(-60.0 * std::numbers::pi / 180.0));
  CHECK(s0.disturbance_name == "none");
  CHECK(plant_parameter(s0.plant, "m1") == Approx(0.05 * 0.8));
  CHECK(plant_parameter(set.scenarios[1].plant, "m1") == Approx(0.05 * 1.2));
  const auto& s3 = set.scenarios[3];
  CHECK(s3.disturbance_name == "sine");
  CHECK(s3.x0[1] == 0.1);  // zipped with the disturbance
  REQUIRE(s3.disturbance.size() == 1);
  CHECK(s3.disturbance[0].amplitude == 0.2);
  std::set<double> angles;
  for (const auto& s : set.scenarios) angles.insert(std::round(s.x0[0] * 180.0 / std::numbers::pi));
  CHECK(angles == std::set<double>{-60, -40, -20, 20, 40, 60});
  CHECK_THAT(scenarios_csv(set), Contains("id,x1_deg,x1,x2,x3,x4,g,L,m1,m2,Ts,disturbance,disturbance_scale,rig\n0,-60,"));
}

TEST_CASE("a study without [scenarios] has its single base scenario", "[scenarios]") {
  const Study study = parse_study(kBase, "x.toml");
  const ScenarioSet set = resolve_scenario_set(study);
  REQUIRE(set.scenarios.size() == 1);
  CHECK(set.name == "base");
  CHECK(set.scenarios[0].x0[0] == study.x0[0]);
  CHECK(plant_parameter(set.scenarios[0].plant, "L") == plant_parameter(study.plant, "L"));
}

TEST_CASE("random axes are reproducible from the seed and within their ranges", "[scenarios]") {
  const std::string sections = R"(
[scenarios.disturbances]
noise = [{ type = "noise", rms = 0.1 }]
none = []
[[scenarios.sets.r]]
samples = 200
x1_deg = { uniform = [-60.0, 60.0] }
L = { relative = 0.2 }
disturbance = ["noise", "none"]
)";
  const Study a = parse_study(kBase + sections, "x.toml");
  const ScenarioSet sa = resolve_scenario_set(a), sb = resolve_scenario_set(a);
  CHECK(scenarios_csv(sa) == scenarios_csv(sb));
  Study other = a;
  other.seed = 4;
  CHECK(scenarios_csv(resolve_scenario_set(other)) != scenarios_csv(sa));
  REQUIRE(sa.scenarios.size() == 200);
  int noise = 0;
  std::set<std::uint64_t> seeds;
  for (const auto& s : sa.scenarios) {
    CHECK(std::abs(s.x0[0]) <= 60.0 * std::numbers::pi / 180.0);
    CHECK(plant_parameter(s.plant, "L") >= 0.4);
    CHECK(plant_parameter(s.plant, "L") <= 0.6);
    if (s.disturbance_name == "noise") {
      ++noise;
      seeds.insert(s.disturbance.at(0).seed);
    }
  }
  CHECK(noise > 60);
  CHECK(noise < 140);
  CHECK(seeds.size() == static_cast<std::size_t>(noise));  // a noise stream per scenario
}

TEST_CASE("robust-pendulum.toml: at least 64 scenarios over the issue's ranges", "[scenarios]") {
  const Study study = load_study(std::string(SMCTUNE_SOURCE_DIR) + "/studies/robust-pendulum.toml");
  const ScenarioSet set = resolve_scenario_set(study);
  CHECK(set.scenarios.size() >= 64);
  std::set<std::string> disturbances;
  std::set<double> m1, L;
  for (const auto& s : set.scenarios) {
    const double deg = s.x0[0] * 180.0 / std::numbers::pi;
    CHECK(std::abs(deg) <= 60.0 + 1e-9);
    CHECK(std::abs(deg) > 1.0);  // 0 excluded
    disturbances.insert(s.disturbance_name);
    m1.insert(plant_parameter(s.plant, "m1") / plant_parameter(study.plant, "m1"));
    L.insert(plant_parameter(s.plant, "L") / plant_parameter(study.plant, "L"));
  }
  CHECK(disturbances == std::set<std::string>{"none", "noise", "sine", "step"});
  CHECK(*m1.begin() == Approx(0.8));
  CHECK(*m1.rbegin() == Approx(1.2));
  CHECK(*L.begin() == Approx(0.8));
  CHECK(*L.rbegin() == Approx(1.2));
  CHECK(resolve_scenario_set(study, "heldout").scenarios.size() >= 32);
}

TEST_CASE("bad [scenarios] input is refused with file:line, key and rule", "[scenarios][refusal]") {
  check_refused("[[scenarios.sets.s]]\nx1_deg = { from = 10.0, to = 10.0, step = 1.0, exclude = [10.0] }\n", "x1_deg = {",
                "scenarios.sets.s[0].x1_deg", "non-empty grid");
  check_refused("[[scenarios.sets.s]]\nx1_deg = { from = 10.0, to = 20.0, count = 0 }\n", "count = 0",
                "scenarios.sets.s[0].x1_deg.count", "1 <= count");
  check_refused("[[scenarios.sets.s]]\nx1_deg = []\n", "x1_deg = []", "scenarios.sets.s[0].x1_deg", "non-empty list");
  check_refused("[[scenarios.sets.s]]\nm1 = { relative = -0.2 }\n", "relative = -0.2",
                "scenarios.sets.s[0].m1.relative", "0 <= relative < 1");
  check_refused("[[scenarios.sets.s]]\nmass = [1.0]\n", "mass = ", "scenarios.sets.s[0].mass", "unknown factor");
  check_refused("[[scenarios.sets.s]]\nx1_deg = [10.0, 95.0]\n", "x1_deg = [", "scenarios.sets.s[0].x1_deg",
                "-90 < x1_deg < 90");
  check_refused("[[scenarios.sets.s]]\nx1_deg = [10.0, 20.0]\nx2 = [0.0]\n", "x2 = [0.0]", "scenarios.sets.s[0].x2",
                "equal lengths");
  check_refused("[[scenarios.sets.s]]\ndisturbance = [\"gust\"]\n", "disturbance = ", "scenarios.sets.s[0].disturbance",
                "profile");
  check_refused("[scenarios]\ndefault = \"nope\"\n", "default = ", "scenarios.default", "the name of a set");
  check_refused("[[scenarios.sets.s]]\nsamples = 4\nx1_deg = { uniform = [30.0, 10.0] }\n", "uniform = ",
                "scenarios.sets.s[0].x1_deg.uniform", "lo <= hi");
}
