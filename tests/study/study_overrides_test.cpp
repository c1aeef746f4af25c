// `--set` applies every override, then validates once (study/study.hpp apply_overrides):
// coupled gains change together; a refusal caused by an override names the --set, not a
// file line; every verb that reads a study goes through it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "study/study.hpp"
#include "util/study_error.hpp"
#include "support/cli_runner.hpp"

using namespace smctune;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const std::string kPaper = std::string(SMCTUNE_SOURCE_DIR) + "/studies/paper-pendulum.toml";
const std::vector<std::string> kCoupled = {"k=1", "k1=2", "k2=3", "eps1=3", "eps2=3"};
const std::string kCoupledFlags = " --set k=1 --set k1=2 --set k2=3 --set eps1=3 --set eps2=3";

std::string refusal(Study study, const std::vector<std::string>& assignments) {
  try {
    apply_overrides(study, assignments);
  } catch (const StudyError& e) {
    return e.what();
  }
  FAIL("accepted");
  return {};
}

}  // namespace

TEST_CASE("apply_overrides: coupled gains change together, validated once", "[study][set]") {
  const Study paper = load_study(kPaper);
  Study s = paper;
  apply_overrides(s, kCoupled);
  CHECK(s.controller.gains.k == 1.0);
  CHECK(s.controller.gains.k1 == 2.0);
  CHECK(s.controller.gains.k2 == 3.0);
  CHECK(s.controller.gains.eps1 == 3.0);
  CHECK(s.controller.gains.eps2 == 3.0);
  // One at a time the first one already breaks continuity: the old path refuses.
  Study one = paper;
  CHECK_THROWS_AS(apply_override(one, "k=1"), StudyError);
}

TEST_CASE("a refusal caused by --set names the --set, not the file", "[study][set][refusal]") {
  const Study paper = load_study(kPaper);
  SECTION("cross-key rule: the flags that set the keys of the rule") {
    const std::string m = refusal(paper, {"k=1", "k1=2", "gamma1=1.3"});
    INFO(m);
    CHECK_THAT(m, Contains("--set k=1"));
    CHECK_THAT(m, Contains("--set k1=2"));
    CHECK_FALSE(m.find("gamma1") != std::string::npos);  // not one of the rule's keys
    CHECK_THAT(m, Contains("continuity"));
    CHECK_FALSE(m.find("paper-pendulum.toml:") != std::string::npos);
  }
  SECTION("Ts <= horizon broken by --set horizon") {
    const std::string m = refusal(paper, {"horizon=1e-4"});
    CHECK_THAT(m, Contains("--set horizon=1e-4"));
    CHECK_THAT(m, Contains("Ts <= horizon"));
  }
  SECTION("a single key's rule names its own --set among several") {
    const std::string m = refusal(paper, {"k=1", "gamma1=3", "k1=2"});
    CHECK_THAT(m, StartsWith("--set gamma1=3:"));
    CHECK_THAT(m, Contains("1 < gamma1 < 2"));
  }
  SECTION("the last --set of a key is the one named") {
    const std::string m = refusal(paper, {"eps2=1", "eps2=2"});
    CHECK_THAT(m, Contains("--set eps2=2"));
    CHECK_FALSE(m.find("--set eps2=1") != std::string::npos);
  }
}

TEST_CASE("simulate with five coupled --set runs the gains a study file would give", "[cli][set]") {
  const std::string dir = test::temporary_directory("multi-set");
  // The same gains written in a study that extends the paper study: the independent run.
  test::write_text(dir + "/coupled.toml", "[study]\nextends = \"" + kPaper +
                                              "\"\nname = \"paper-pendulum\"\n[controller]\nk = 1\nk1 = 2\nk2 = 3\neps1 = 3\neps2 = 3\n");
  const auto flags = test::run_cli("simulate studies/paper-pendulum.toml" + kCoupledFlags + " --json --out '" + dir + "/a'");
  INFO(flags.err);
  REQUIRE(flags.exit_code == 0);
  const auto file = test::run_cli("simulate '" + dir + "/coupled.toml' --json --out '" + dir + "/b'");
  REQUIRE(file.exit_code == 0);
  CHECK(flags.out == file.out);
  const auto paper = test::run_cli("simulate studies/paper-pendulum.toml --law pdprl --json --out '" + dir + "/c'");
  const auto runs = nlohmann::json::parse(flags.out);
  REQUIRE(runs.size() == 3);
  CHECK(runs[2]["metrics"] != nlohmann::json::parse(paper.out)[0]["metrics"]);  // the gains reached the loop

  const auto refused = test::run_cli("simulate studies/paper-pendulum.toml --set k=1 --set k1=2 --out '" + dir + "/d'");
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Contains("--set k=1, --set k1=2"));
  CHECK_THAT(refused.err, Contains("continuity"));
  CHECK(refused.out.empty());
  CHECK_FALSE(std::filesystem::exists(dir + "/d"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("every verb that takes --set applies all, then validates", "[cli][set]") {
  const std::string dir = test::temporary_directory("multi-set-verbs");
  const auto reach = test::run_cli("reach studies/paper-reaching.toml --law pdprl --s0 5" + kCoupledFlags + " --json");
  INFO(reach.err);
  CHECK(reach.exit_code == 0);
  const auto evaluate = test::run_cli("evaluate studies/robust-pendulum.toml --set horizon=0.2 --law pdprl" + kCoupledFlags +
                                      " --json --out '" + dir + "/e'");
  INFO(evaluate.err);
  CHECK(evaluate.exit_code == 0);
  // tune, pareto and fit refuse a broken pair the same way (validation before any work).
  for (const std::string verb : {"tune studies/tune-pendulum.toml", "pareto studies/pareto-pendulum.toml",
                                 "fit studies/fit-reaching.toml"}) {
    const auto run = test::run_cli(verb + " --set k=1 --set k1=2 --quiet --out '" + dir + "/t'");
    CAPTURE(verb, run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Contains("--set k=1, --set k1=2"));
    CHECK_FALSE(std::filesystem::exists(dir + "/t"));
  }
  std::filesystem::remove_all(dir);
}
