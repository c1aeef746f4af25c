// The [objective] table: terms, aggregates, scales and metric settings are read with
// their defaults; bad input (unknown objective, CVaR alpha outside (0, 1), negative
// weight, bad band) is refused with file:line, key and rule.
#include <catch2/catch.hpp>

#include <string>

#include "evaluate/objective_spec.hpp"
#include "objectives/objective_catalog.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

const std::string kBase = R"([study]
name = "t"
[initial]
x1_deg = -60.0
[controller]
laws = ["pdprl"]
gamma1 = 1.05
gamma2 = 1.05
p = 0.6
phi_s = 3.0
)";

void check_refused(const std::string& sections, int line, const std::string& key, const std::string& rule) {
  try {
    (void)parse_study(kBase + sections, "x.toml");
    FAIL("accepted: " << sections);
  } catch (const StudyError& e) {
    const std::string what = e.what();
    INFO(what);
    const int base_lines = 10;
    CHECK_THAT(what, Contains("x.toml:" + std::to_string(base_lines + line) + ":"));
    CHECK_THAT(what, Contains("key '" + key + "'"));
    CHECK_THAT(what, Contains(rule));
  }
}

}  // namespace

TEST_CASE("[objective] terms, aggregates, scales and metric settings", "[objective]") {
  const Study study = parse_study(kBase + R"([objective]
failure_weight = 3.0
[objective.terms]
settling_time_x1 = { weight = 2.0, aggregate = "cvar", alpha = 0.8, scale = "baseline" }
chattering_tv = 0.5
overshoot_x1 = { aggregate = "percentile", q = 75, scale = 0.1 }
[objective.metrics]
band_x3 = { relative = 0.05, if_zero = 0.02 }
highpass_cutoff_hz = 50.0
)", "x.toml");
  const ObjectiveSpec& s = study.objective;
  CHECK(s.cost.failure_weight == 3.0);
  REQUIRE(s.cost.terms.size() == 3);
  // Terms are read in key order: chattering_tv, overshoot_x1, settling_time_x1.
  CHECK(s.cost.terms[0].objective == *find_objective("chattering_tv"));
  CHECK(s.cost.terms[0].weight == 0.5);
  CHECK(s.cost.terms[0].aggregate.kind == AggregateKind::mean);
  CHECK(s.cost.terms[1].aggregate.kind == AggregateKind::percentile);
  CHECK(s.cost.terms[1].aggregate.parameter == 75.0);
  CHECK(s.cost.terms[1].scale == 0.1);
  CHECK(s.cost.terms[2].aggregate.kind == AggregateKind::cvar);
  CHECK(s.cost.terms[2].aggregate.parameter == 0.8);
  CHECK(s.cost.terms[2].scale_is_baseline);
  CHECK(s.metrics.bands[2].relative);
  CHECK(s.metrics.bands[2].width == 0.05);
  CHECK(s.metrics.bands[2].if_zero == 0.02);
  CHECK(s.metrics.highpass_cutoff_hz == 50.0);

  const ObjectiveSpec d = parse_study(kBase, "x.toml").objective;
  REQUIRE(d.cost.terms.size() == 1);
  CHECK(d.cost.terms[0].objective == *find_objective("settling_time_x1"));
}

TEST_CASE("bad [objective] input is refused with file:line, key and rule", "[objective][refusal]") {
  check_refused("[objective.terms]\nsettling_time = 1.0\n", 2, "objective.terms.settling_time", "known objective");
  check_refused("[objective.terms]\nchattering_tv = { aggregate = \"cvar\", alpha = 1.0 }\n", 2,
                "objective.terms.chattering_tv.alpha", "0 < alpha < 1");
  check_refused("[objective.terms]\nchattering_tv = { aggregate = \"cvar\", alpha = 0.0 }\n", 2,
                "objective.terms.chattering_tv.alpha", "0 < alpha < 1");
  check_refused("[objective.terms]\nchattering_tv = { aggregate = \"median\" }\n", 2,
                "objective.terms.chattering_tv.aggregate", "one of {mean, max, percentile, cvar}");
  check_refused("[objective.terms]\neffort = -1.0\n", 2, "objective.terms.effort", ">= 0");
  check_refused("[objective.terms]\neffort = { scale = 0.0 }\n", 2, "objective.terms.effort.scale", "scale > 0");
  check_refused("[objective]\nfailure_weigth = 1.0\n", 2, "objective.failure_weigth", "known keys");
  check_refused("[objective.metrics]\nband_x1 = { relative = -0.02 }\n", 2, "objective.metrics.band_x1.relative",
                "width > 0");
}

TEST_CASE("a high-pass cut-off above Nyquist is refused when the evaluator is built", "[objective][refusal]") {
  // 1 / (2 Ts) = 500 Hz at Ts = 1e-3: checked against every scenario's Ts.
  const Study study = parse_study(kBase + "[objective.metrics]\nhighpass_cutoff_hz = 600.0\n", "x.toml");
  CHECK(study.objective.metrics.problem(1e-3, 10.0).has_value());
  CHECK_FALSE(study.objective.metrics.problem(1e-4, 10.0).has_value());
}
