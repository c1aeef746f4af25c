// `smctune tune` on a rig whose velocity filter the search moves (tune-pendulum, 1 s
// horizon, 2 + 2 scenarios, 12 CMA-ES evaluations): tuned.json names the moved key, holds
// the baseline gains behind the tuned filter (the baseline's gains, the tuned tau) and a
// fourth comparison, role heldout_same_estimator; the report's Answer says what moved and
// whether the requirements hold against that baseline, and gives it a fourth column in
// every headline row.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/short_tune_pendulum_study.hpp"
#include "support/study_text.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

TEST_CASE("the report's answer compares with the baseline behind the tuned estimator", "[cli][report][estimator]") {
  const std::string dir = test::temporary_directory("same-estimator-answer");
  test::write_text(dir + "/s.toml", test::two_set_tune_pendulum_study(
                                        "answer", "[[tune.stage]]\nalgorithm = \"cmaes\"\nmax_evaluations = 12\n"));
  const auto run = test::run_cli("tune '" + dir + "/s.toml' --quiet --out '" + dir + "/run'");
  INFO(run.err);
  REQUIRE((run.exit_code == 0 || run.exit_code == 3));
  const nlohmann::json t = nlohmann::json::parse(test::slurp(dir + "/run/tuned.json"));
  REQUIRE(t["same_estimator_moved"] == nlohmann::json::array({"velocity_tau"}));
  const auto& tuned = t["gains"];
  const auto& baseline = t["baseline_gains"];
  const auto& same = t["baseline_same_estimator_gains"];
  CHECK(tuned["velocity_tau"] != baseline["velocity_tau"]);
  for (const auto& [name, value] : baseline.items()) {
    INFO(name);
    CHECK(same[name] == (name == "velocity_tau" ? tuned[name] : value));
  }
  REQUIRE(t["comparison"].size() == 4);
  const auto& c = t["comparison"][3];
  CHECK(c["role"] == "heldout_same_estimator");
  CHECK(c["set"] == "other");
  CHECK(t.contains("baseline_heldout_same_estimator_set"));

  const std::string md = test::slurp(dir + "/run/report.md");
  const std::string answer = md.substr(md.find("## Answer"), md.find("![responses]") - md.find("## Answer"));
  CHECK_THAT(answer, Contains("The search also moved the velocity estimator, which is software: velocity_tau "));
  CHECK_THAT(answer, Contains(c["requirements_hold"].get<bool>() ? "Against that baseline the requirements hold too"
                                                                  : "Against that baseline the requirements do **not** all hold"));
  CHECK_THAT(answer, Contains("| held-out, on the rig, baseline behind the tuned estimator |"));
  std::istringstream lines(answer);
  int rows = 0;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("| settling_time_", 0) == 0 || line.rfind("| chattering_", 0) == 0) {
      ++rows;
      int bars = 0;
      for (char ch : line) bars += ch == '|';
      CHECK(bars == 5);  // metric, rig, ideal model, behind the tuned estimator
    }
  CHECK(rows >= 4);
}
