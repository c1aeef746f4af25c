// The two seeds of a study (src/study/study.hpp): the problem seed ([scenarios] seed,
// --scenario-seed) draws the random scenario axes and every noise stream; the search seed
// ([tune] seed, --seed) seeds the optimisers only. [study] seed sets both. Checked on the
// parsed study and end to end: a tune with another --seed has the same scenarios and the
// same baseline numbers (only the search differs), another --scenario-seed changes them;
// run.json and the report's regenerate command carry both seeds when they differ.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "study/study.hpp"
#include "util/study_error.hpp"
#include "support/cli_runner.hpp"
#include "support/paper_controller_section.hpp"
#include "support/study_text.hpp"

using namespace smctune;
using Catch::Matchers::Contains;
using smctune::test::slurp;

namespace {

std::string replace_once(std::string text, const std::string& what, const std::string& with) {
  const auto at = text.find(what);
  REQUIRE(at != std::string::npos);
  return text.replace(at, what.size(), with);
}

// A tuning study with a random axis (initial angle, disturbance) and a noise profile: the
// scenarios and the noise realisations both come from the problem seed.
std::string seeded_study(const std::string& extra) {
  return R"([study]
name = "seeded-tune"
seed = 3
[plant]
type = "cart_pendulum"
[simulation]
Ts = 1e-3
horizon = 1.0
)" + test::paper_controller_section() + R"([scenarios]
default = "drawn"
[scenarios.disturbances]
noise = [{ type = "noise", rms = 0.5, omega_c = 10.0, components = 4 }]
[[scenarios.sets.drawn]]
samples = 2
x1_deg = { uniform = [-40.0, 40.0] }
disturbance = ["noise"]
[objective.terms]
settling_time_x1 = { weight = 1.0, aggregate = "mean", scale = "baseline" }
chattering_tv = { weight = 0.5, aggregate = "mean", scale = "baseline" }
[tune]
scenario_set = "drawn"
[tune.free]
k2 = { lower = 1.0, upper = 20.0, log = true }
lambda1 = { lower = 1.0, upper = 10.0, log = true }
[[tune.stage]]
algorithm = "GN_CRS2_LM"
max_evaluations = 12
)" + extra;
}

}  // namespace

TEST_CASE("seeds: [study] seed sets both, [scenarios] and [tune] seed each their own", "[study][seed]") {
  const Study both = parse_study(seeded_study(""), "s.toml");
  CHECK(both.seed == 3);
  CHECK(both.search_seed == 3);
  const std::string text = seeded_study("");
  const Study split = parse_study(replace_once(replace_once(text, "[scenarios]\n", "[scenarios]\nseed = 9\n"),
                                                     "[tune]\n", "[tune]\nseed = 6\n"),
                                  "s.toml");
  CHECK(split.seed == 9);
  CHECK(split.search_seed == 6);
  // The noise profile's streams follow the problem seed, not the search seed.
  Study other_search = split;
  set_search_seed(other_search, 7);
  CHECK(resolve_scenario_set(other_search, "drawn").scenarios.at(1).disturbance.at(0).seed ==
        resolve_scenario_set(split, "drawn").scenarios.at(1).disturbance.at(0).seed);
  Study other_problem = split;
  set_scenario_seed(other_problem, 10);
  CHECK(resolve_scenario_set(other_problem, "drawn").scenarios.at(0).x0[0] !=
        resolve_scenario_set(split, "drawn").scenarios.at(0).x0[0]);
}

TEST_CASE("seeds: a negative or non-integer [tune] or [scenarios] seed is refused with file:line:col", "[study][seed]") {
  const std::string text = seeded_study("");
  const auto refusal = [](const std::string& study) {
    try {
      (void)parse_study(study, "s.toml");
    } catch (const StudyError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refusal(replace_once(text, "[tune]\n", "[tune]\nseed = -1\n")),
             Contains("s.toml:") && Contains("key 'tune.seed': rule seed >= 0, got -1"));
  CHECK_THAT(refusal(replace_once(text, "[scenarios]\n", "[scenarios]\nseed = 1.5\n")),
             Contains("s.toml:") && Contains("scenarios.seed"));
}

TEST_CASE("seeds: --seed changes the search only, --scenario-seed the problem", "[tune][cli][seed]") {
  const std::string dir = test::temporary_directory("tune-seeds");
  test::write_text(dir + "/s.toml", seeded_study(""));
  const auto tune = [&](const std::string& flags, const std::string& out) {
    const auto r = test::run_cli("tune '" + dir + "/s.toml' " + flags + " --quiet --no-report --out '" + dir + "/" + out + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(slurp(dir + "/" + out + "/tuned.json"));
  };
  const nlohmann::json one = tune("", "one");
  const nlohmann::json two = tune("--seed 2", "two");
  const nlohmann::json problem = tune("--scenario-seed 2", "problem");
  // Same problem: the baseline's figures on the tuning set, bit for bit.
  CHECK(one["baseline_tuning_set"] == two["baseline_tuning_set"]);
  CHECK(one["seed"] == 3);
  CHECK(two["seed"] == 2);
  // Another search from the same start: the searched points differ.
  CHECK(slurp(dir + "/one/history.csv") != slurp(dir + "/two/history.csv"));
  // Another problem: other draws and noise, other baseline numbers.
  CHECK(one["baseline_tuning_set"] != problem["baseline_tuning_set"]);
  CHECK(two["provenance"]["search_seed"] == 2);
  CHECK(two["provenance"]["scenario_seed"] == 3);

  // run.json keeps both seeds when they differ; the report's command regenerates the run.
  const nlohmann::json run = nlohmann::json::parse(slurp(dir + "/two/run.json"));
  CHECK(run["seed"] == 2);
  CHECK(run["scenario_seed"] == 3);
  CHECK(!nlohmann::json::parse(slurp(dir + "/one/run.json")).contains("scenario_seed"));
  const auto report = test::run_cli("report '" + dir + "/two'");
  INFO(report.err);
  REQUIRE(report.exit_code == 0);
  CHECK_THAT(slurp(dir + "/two/report.md"), Contains("--seed 2 --scenario-seed 3"));
  std::filesystem::remove_all(dir);
}
