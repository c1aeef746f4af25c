// [requirements]: parsing with refusals that name file:line:column, key, rule and value;
// limits resolved against the baseline evaluation; margins and feasibility recomputed
// here from the per-scenario values by hand.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <string>

#include "evaluate/evaluator.hpp"
#include "evaluate/requirements.hpp"
#include "study/study.hpp"
#include "study/study_problems.hpp"
#include "util/study_error.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

// A study of two lines ([study] name) plus `body` (so body's first line is line 3).
RequirementsSpec read_requirements(const std::string& body) {
  return parse_study("[study]\nname = \"r\"\n" + body, "req.toml").requirements;
}

}  // namespace

TEST_CASE("requirements parse: absolute, baseline, baseline factor, min, several per objective", "[requirements]") {
  const RequirementsSpec spec = read_requirements(R"([requirements]
settling_time_x3 = { aggregate = "max", max = 8.0 }
max_abs_u = { aggregate = "max", max = "baseline" }
chattering_energy = { aggregate = "mean", max = { baseline = 0.5 } }
final_abs_x3 = [{ aggregate = "percentile", q = 75, max = 0.1, min = 0.0 }, { aggregate = "cvar", alpha = 0.8, max = 0.2 }]
)");
  REQUIRE(spec.requirements.size() == 5);
  REQUIRE(spec.needs_baseline());
  // toml++ keeps keys sorted: chattering_energy, final_abs_x3 (x2), max_abs_u, settling_time_x3.
  const Requirement& ce = spec.requirements[0];
  CHECK(ce.objective == "chattering_energy");
  CHECK(ce.max->relative_to_baseline);
  CHECK(ce.max->value == 0.5);
  CHECK_FALSE(ce.min);
  CHECK(spec.requirements[1].aggregate.kind == AggregateKind::percentile);
  CHECK(spec.requirements[1].aggregate.parameter == 75.0);
  CHECK(spec.requirements[1].min->value == 0.0);
  CHECK(spec.requirements[2].aggregate.kind == AggregateKind::cvar);
  CHECK(spec.requirements[2].aggregate.parameter == 0.8);
  CHECK(spec.requirements[3].max->relative_to_baseline);
  CHECK(spec.requirements[3].max->value == 1.0);
  CHECK(spec.requirements[4].max->value == 8.0);
  CHECK_FALSE(spec.requirements[4].max->relative_to_baseline);
}

TEST_CASE("bad requirements are refused with file:line:column, key, rule and value", "[requirements]") {
  struct Case {
    std::string body;
    std::string where, key, rule, got;
  };
  const std::vector<Case> cases = {
      {"settling_x9 = { max = 1.0 }", "req.toml:4:15", "requirements.settling_x9", "a known objective", "\"settling_x9\""},
      {"max_abs_u = { aggregate = \"mean\" }", "req.toml:4:13", "requirements.max_abs_u", "at least one of max, min", "neither"},
      {"max_abs_u = { max = { baseline = -1 } }", "req.toml:4:34", "requirements.max_abs_u.max.baseline", "factor > 0", "-1"},
      {"max_abs_u = { max = \"paper\" }", "req.toml:4:21", "requirements.max_abs_u.max", "\"baseline\"", "\"paper\""},
      {"max_abs_u = { aggregate = \"median\", max = 1 }", "req.toml:4:27", "requirements.max_abs_u.aggregate", "one of",
       "\"median\""},
      {"max_abs_u = { aggregate = \"percentile\", q = 150, max = 1 }", "req.toml:4:45", "requirements.max_abs_u.q",
       "0 < q <= 100", "150"},
      {"max_abs_u = { max = 1, min = 2 }", "req.toml:4:30", "requirements.max_abs_u.min", "min <= max", "2 > 1"},
      {"max_abs_u = { max = 1, weight = 2 }", "req.toml:4:33", "requirements.max_abs_u.weight", "known keys", "2"},
      {"max_abs_u = 3.0", "req.toml:4:13", "requirements.max_abs_u", "a table", "3"},
  };
  for (const Case& c : cases) {
    DYNAMIC_SECTION(c.body) {
      try {
        (void)read_requirements("[requirements]\n" + c.body + "\n");
        FAIL("accepted");
      } catch (const StudyError& e) {
        const std::string m = e.what();
        CHECK_THAT(m, Contains(c.where));
        CHECK_THAT(m, Contains("'" + c.key + "'"));
        CHECK_THAT(m, Contains(c.rule));
        CHECK_THAT(m, Contains("got " + c.got));
      }
    }
  }
}

TEST_CASE("an unknown [requirements] key is refused when the study is read", "[requirements]") {
  const std::string text = std::string(R"([study]
name = "r"
[controller]
laws = ["pdprl"]
[requirements]
)") + "max_abs_u = { max = \"baseline\", typo = 1 }\n";
  CHECK_THROWS_WITH(parse_study(text, "r.toml"), Contains("r.toml:6:40") && Contains("requirements.max_abs_u.typo"));
}

TEST_CASE("limits resolve against the baseline and margins match a hand computation", "[requirements]") {
  Study study = load_study(std::string(SMCTUNE_SOURCE_DIR) + "/studies/robust-pendulum.toml");
  apply_override(study, "horizon=1.5");
  const Evaluator evaluator(evaluation_inputs(study));
  const Evaluation base = evaluator.evaluate_baseline(LawKind::pdprl);
  ControllerSpec other = evaluator.baseline_controller();
  other.gains.k *= 2.0;
  other.gains.eps1 += other.gains.k / 2.0;  // keeps k + k1 + k2 = eps1 + eps2
  const Evaluation tuned = evaluator.evaluate(other, LawKind::pdprl);

  const RequirementsSpec spec = read_requirements(R"([requirements]
max_abs_u = [{ aggregate = "max", max = "baseline" }, { aggregate = "mean", max = { baseline = 0.5 } }]
settling_time_x1 = { aggregate = "mean", min = 0.01, max = 100.0 }
)");
  const std::vector<ResolvedLimit> limits = resolve_requirements(spec, &base);
  REQUIRE(limits.size() == 4);
  const std::size_t u = *find_objective("max_abs_u"), st = *find_objective("settling_time_x1");
  const auto column = [](const Evaluation& e, std::size_t k) {
    std::vector<double> v;
    for (const ScenarioOutcome& s : e.scenarios) v.push_back(s.values[k]);
    return v;
  };
  const auto bu = column(base, u), tu = column(tuned, u), ts = column(tuned, st);
  const double base_max = *std::max_element(bu.begin(), bu.end());
  const double base_mean = std::accumulate(bu.begin(), bu.end(), 0.0) / static_cast<double>(bu.size());
  CHECK(limits[0].limit == base_max);
  CHECK(limits[1].limit == Approx(0.5 * base_mean).epsilon(1e-14));
  CHECK(limits[2].sense == LimitSense::at_most);  // per entry: its max, then its min
  CHECK(limits[3].sense == LimitSense::at_least);
  const RequirementCheck self = check_requirements(limits, base);
  CHECK(self.margins[0].g == 0.0);  // the baseline meets a baseline limit exactly
  CHECK(self.margins[0].holds);
  CHECK_FALSE(self.margins[1].holds);  // half its own mean peak force: violated
  CHECK(self.margins[1].g == Approx((base_mean - 0.5 * base_mean) / (0.5 * base_mean)).epsilon(1e-12));
  CHECK_FALSE(self.feasible);

  const RequirementCheck c = check_requirements(limits, tuned);
  const double tuned_max = *std::max_element(tu.begin(), tu.end());
  CHECK(c.margins[0].value == tuned_max);
  CHECK(c.margins[0].g == Approx((tuned_max - base_max) / base_max).epsilon(1e-12));
  const double mean_settling = std::accumulate(ts.begin(), ts.end(), 0.0) / static_cast<double>(ts.size());
  CHECK(c.margins[2].g == Approx((mean_settling - 100.0) / 100.0).epsilon(1e-12));
  CHECK(c.margins[3].g == Approx((0.01 - mean_settling) / 0.01).epsilon(1e-12));
  double violation = 0.0;
  bool feasible = true;
  for (const RequirementMargin& m : c.margins) {
    violation += std::max(0.0, m.g);
    feasible = feasible && m.g <= 0.0;
  }
  CHECK(c.total_violation == violation);
  CHECK(c.feasible == feasible);
}
