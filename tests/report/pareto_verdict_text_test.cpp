// The Pareto verdict: tune/ judges the claim from the fronts' hypervolumes and dominated
// shares (pareto_verdict, typed), report/ writes its sentence (pareto_verdict_text): each
// outcome from fronts built to have it, and the numbers as pareto.json quotes them.
#include <catch2/catch.hpp>

#include "report/pareto_report.hpp"
#include "tune/pareto_study.hpp"

using namespace smctune;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

TEST_CASE("the verdict's outcome follows hypervolume and dominance, and its sentence quotes both", "[pareto][report]") {
  const std::vector<LawKind> laws = {LawKind::fprl, LawKind::pdprl};
  // share[i][j]: of law i's front, the part dominated by law j's.
  SECTION("supported: the PDPRL larger and dominating more") {
    const ParetoVerdict v = pareto_verdict(laws, {0.3, 0.4}, {{0.0, 0.5}, {0.1, 0.0}}, {});
    CHECK(v.outcome == VerdictOutcome::supported);
    REQUIRE(v.against.size() == 1);
    CHECK(v.against[0].law == LawKind::fprl);
    CHECK(pareto_verdict_text(v) ==
          "PDPRL's tuned front beats every other law's; against FPRL: hypervolume 0.4000 vs 0.3000, 50 % of FPRL's "
          "front dominated by PDPRL's, 10 % of PDPRL's by FPRL's");
  }
  SECTION("refuted: another law larger and dominating more") {
    const ParetoVerdict v = pareto_verdict(laws, {0.5, 0.4}, {{0.0, 0.0}, {0.25, 0.0}}, {});
    CHECK(v.outcome == VerdictOutcome::refuted);
    CHECK_THAT(pareto_verdict_text(v), StartsWith("another law's tuned front beats PDPRL's; against FPRL"));
    CHECK_THAT(pareto_verdict_text(v), Contains("25 % of PDPRL's by FPRL's"));
  }
  SECTION("mixed: larger but dominated more") {
    const ParetoVerdict v = pareto_verdict(laws, {0.3, 0.4}, {{0.0, 0.0}, {0.2, 0.0}},
                                           {{LawKind::pdprl, 1.0, 2.5, 7}, {LawKind::fprl, 2.5, 3.0, 2}});
    CHECK(v.outcome == VerdictOutcome::mixed);
    CHECK(to_string(v.outcome) == "mixed");
    CHECK_THAT(pareto_verdict_text(v),
               Contains("; lowest chattering for a given speed (all-law front): PDPRL on speed 1..2.5 (7 points), "
                        "FPRL on speed 2.5..3 (2 points)"));
  }
  SECTION("not assessed without the PDPRL and another law") {
    const ParetoVerdict v = pareto_verdict({LawKind::fprl, LawKind::dprl}, {0.3, 0.4}, {{0.0, 0.1}, {0.1, 0.0}}, {});
    CHECK(v.outcome == VerdictOutcome::not_assessed);
    CHECK(v.against.empty());
    CHECK(pareto_verdict_text(v) == "the claim needs the PDPRL and at least one other law in [pareto].laws");
  }
}
