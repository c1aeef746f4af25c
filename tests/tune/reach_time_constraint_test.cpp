// The [tune] reach_time_max constraint: the penalty is zero exactly on
// the feasible side and grows with T_inf / reach_time_max; bad settings are refused; a
// tune under a tight limit returns gains that honour it (checked by an independent
// quadrature of their T_inf).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/reaching_time.hpp"
#include "util/study_error.hpp"
#include "study/study.hpp"
#include "support/cli_runner.hpp"
#include "tune/reach_time_constraint.hpp"
#include "tune/tune_settings.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

TuneSettings settings_from(const std::string& extra, const std::string& law = "pdprl") {
  const Study study = parse_study("[tune]\nlaw = \"" + law + "\"\n" + extra +
                                      "\n[tune.free]\nk2 = { lower = 1.0, upper = 20.0 }\n[[tune.stage]]\nalgorithm = \"LN_BOBYQA\"\n",
                                  "t.toml");
  return study.tune.value();
}

}  // namespace

TEST_CASE("reach-time penalty: zero when feasible, proportional overshoot otherwise", "[tune][reach_time]") {
  const ReachingGains paper;  // T_inf = 0.3765 s for the PDPRL
  const double t_inf = *reaching_time_supremum(LawKind::pdprl, paper);
  const auto loose = ReachTimeConstraint::from_settings(settings_from("reach_time_max = 0.5"), false, 1);
  REQUIRE(loose);
  CHECK(loose->reach_time(paper) == Approx(t_inf).epsilon(1e-12));
  CHECK(loose->penalty(paper) == 0.0);
  const auto tight = ReachTimeConstraint::from_settings(settings_from("reach_time_max = 0.2\nreach_time_penalty = 3.0"), false, 1);
  CHECK(tight->penalty(paper) == Approx(3.0 * (t_inf / 0.2 - 1.0)).epsilon(1e-12));
  const ReachTimeCheck check = tight->check(paper);
  CHECK(check.reach_time - check.reach_time_max == Approx(t_inf - 0.2).epsilon(1e-12));
  CHECK(check.exact_reach_time == Approx(t_inf).epsilon(1e-12));
  CHECK_FALSE(ReachTimeConstraint::from_settings(settings_from(""), false, 1));
}

TEST_CASE("reach-time surrogate follows the exact supremum under the fixed-time condition", "[tune][reach_time]") {
  const auto c = ReachTimeConstraint::from_settings(settings_from("reach_time_max = 0.5\nreach_time_model = \"surrogate\""), true, 1);
  REQUIRE(c);
  ReachingGains g;  // paper gains satisfy alpha1 + alpha2 = 2, beta1 + beta2 = 2
  const double exact = *reaching_time_supremum(LawKind::pdprl, g);
  CHECK(c->reach_time(g) == Approx(exact).epsilon(0.15));
  CHECK(c->check(g).model.value().r2_holdout > 0.99);
  CHECK_THROWS_AS(ReachTimeConstraint::from_settings(settings_from("reach_time_max = 0.5\nreach_time_model = \"surrogate\""), false, 1),
                  StudyError);
}

TEST_CASE("reach-time settings are validated", "[tune][reach_time]") {
  const auto refused = [](const std::string& extra, const std::string& law, const std::string& rule) {
    try {
      settings_from(extra, law);
      FAIL("accepted " << extra);
    } catch (const StudyError& e) {
      INFO(e.what());
      CHECK_THAT(std::string(e.what()), Contains("t.toml:"));
      CHECK_THAT(std::string(e.what()), Contains(rule));
    }
  };
  refused("reach_time_max = -1.0", "pdprl", "reach_time_max > 0");
  refused("reach_time_max = 0.4", "fprl", "fixed-time law");
  refused("reach_time_max = 0.4\nreach_time_model = \"surrogate\"", "dprl", "models the PDPRL");
  refused("reach_time_model = \"guess\"", "pdprl", "one of {exact, surrogate}");
}

TEST_CASE("tune under a tight reach_time_max returns gains that honour it", "[tune][reach_time][cli]") {
  const std::string dir = test::temporary_directory("reach-tune");
  const std::string study = R"([study]
name = "reach-tune"
seed = 3
[initial]
x1_deg = -30.0
[simulation]
horizon = 2.0
[controller]
laws = ["pdprl"]
fixed_time = true
[scenarios]
default = "one"
[scenarios.disturbances]
none = []
[[scenarios.sets.one]]
x1_deg = [-30.0]
disturbance = ["none"]
[objective.terms]
chattering_tv = { weight = 1.0, aggregate = "mean", scale = "baseline" }
[tune]
reach_time_max = 0.3
reach_time_penalty = 1000.0
[tune.free]
k = { lower = 0.5, upper = 20.0, log = true }
k2 = { lower = 0.5, upper = 20.0, log = true }
eps1_share = { lower = 0.1, upper = 0.9 }
beta2 = { lower = 0.2, upper = 0.9 }
[[tune.stage]]
algorithm = "LN_BOBYQA"
max_evaluations = 60
)";
  test::write_text(dir + "/s.toml", study);
  const auto run = test::run_cli("tune '" + dir + "/s.toml' --out '" + dir + "/out' --quiet");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  std::ifstream in(dir + "/out/tuned.json");
  const auto j = nlohmann::json::parse(in);
  ReachingGains g;
  for (const char* name : {"k", "k1", "k2", "eps1", "eps2", "alpha1", "alpha2", "beta1", "beta2"}) {
    const double v = j["gains"][name];
    if (std::string(name) == "k") g.k = v;
    if (std::string(name) == "k1") g.k1 = v;
    if (std::string(name) == "k2") g.k2 = v;
    if (std::string(name) == "eps1") g.eps1 = v;
    if (std::string(name) == "eps2") g.eps2 = v;
    if (std::string(name) == "alpha1") g.alpha1 = v;
    if (std::string(name) == "alpha2") g.alpha2 = v;
    if (std::string(name) == "beta1") g.beta1 = v;
    if (std::string(name) == "beta2") g.beta2 = v;
  }
  const double t_inf = *reaching_time_supremum(LawKind::pdprl, g);
  CHECK(j["baseline_reach_time_constraint"]["residual"].get<double>() > 0.0);  // the paper's gains violate 0.3 s
  CHECK(t_inf <= 0.3 * 1.02);
  CHECK(j["reach_time_constraint"]["reach_time"].get<double>() == Approx(t_inf).epsilon(1e-9));
  std::filesystem::remove_all(dir);
}
