// The held-out comparison against the baseline gains behind the tuned velocity estimator
// (tune/tune_study.hpp, role "heldout_same_estimator"): present exactly when the search
// moved a filtered-difference or Levant estimator; its baseline is the baseline gains
// evaluated with the tuned estimator, which a study whose [rig] sets the tuned tau
// reproduces bit for bit through its own evaluator; its tuned side is the held-out
// set's; its limits are resolved on its own baseline. The shipped study's rig, search
// space and requirements on a 1 s horizon, 2 scenarios, a few evaluations.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstring>
#include <string>

#include "study/study.hpp"
#include "study/study_problems.hpp"
#include "support/short_tune_pendulum_study.hpp"
#include "support/cli_runner.hpp"
#include "tune/tune_comparison.hpp"
#include "tune/tune_study.hpp"

using namespace smctune;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string exact_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

TuneStudyResult short_tune(const Study& study) { return tune_study(tune_problem(study), {}); }

}  // namespace

TEST_CASE("the held-out set against the baseline gains behind the tuned velocity estimator", "[tune][estimator]") {
  const std::string dir = test::temporary_directory("same-estimator");
  // One CMA-ES generation (its points are drawn around the start in every coordinate)
  // after the helper's COBYLA stage.
  test::write_text(dir + "/s.toml", test::short_tune_pendulum_study(
                                        "same-estimator", "[[tune.stage]]\nalgorithm = \"cmaes\"\nmax_evaluations = 16\n"));
  const Study study = load_study(dir + "/s.toml");
  const TuneStudyResult r = short_tune(study);
  const ControllerSpec baseline = r.space.controller(r.space.decision(r.space.baseline()));
  REQUIRE(r.heldout);
  REQUIRE(r.tuned.velocity.kind == VelocityEstimate::filtered_difference);
  REQUIRE(r.tuned.velocity.tau != baseline.velocity.tau);
  REQUIRE(r.heldout_same_estimator);
  const SetComparison& c = *r.heldout_same_estimator;
  CHECK(c.role == "heldout_same_estimator");
  CHECK(same_bits(c.tuned.cost, r.heldout->tuned.cost));

  // The same baseline through a study whose rig has the tuned tau, and its own evaluator.
  Study with_tau = study;
  apply_override(with_tau, "velocity_tau=" + exact_text(r.tuned.velocity.tau));
  const Evaluator evaluator(evaluation_inputs(with_tau, "tiny"));
  ControllerSpec paper_behind_tuned_filter = baseline;
  paper_behind_tuned_filter.velocity = evaluator.baseline_controller().velocity;
  CHECK(paper_behind_tuned_filter.velocity == r.tuned.velocity);
  const Evaluation independent = evaluator.evaluate(paper_behind_tuned_filter, LawKind::pdprl);
  // (Not the cost: its "baseline" scales are each evaluator's own baseline's.)
  CHECK(independent.failures == c.baseline.failures);
  REQUIRE(independent.aggregated.size() == c.baseline.aggregated.size());
  for (std::size_t k = 0; k < independent.aggregated.size(); ++k) {
    INFO("objective " << k);
    CHECK(same_bits(independent.aggregated[k].mean, c.baseline.aggregated[k].mean));
  }
  // Not the held-out baseline behind the reference filter.
  CHECK_FALSE(same_bits(c.baseline.cost, r.heldout->baseline.cost));

  // Limits resolved on this baseline: the settling requirement is 0.92 x its mean.
  const auto changes = compare_with_baseline(r);
  REQUIRE(changes.size() == 4);
  CHECK(changes.back().role == "heldout_same_estimator");
  bool settling_seen = false;
  for (const RequirementChange& q : changes.back().requirements) {
    if (q.tuned.limit.label() != "settling_time_x1 mean <= 0.92 x baseline") continue;
    settling_seen = true;
    CHECK(q.baseline.value == Approx(q.tuned.limit.limit / 0.92).epsilon(1e-12));
  }
  CHECK(settling_seen);
}

TEST_CASE("no estimator comparison where the estimator did not move or is exact", "[tune][estimator]") {
  const std::string dir = test::temporary_directory("same-estimator-none");
  // 8 COBYLA evaluations in 17 coordinates: its first steps move one coordinate each, and
  // tau (the last) is not among them.
  test::write_text(dir + "/unmoved.toml", test::short_tune_pendulum_study("unmoved-tau"));
  const TuneStudyResult unmoved = short_tune(load_study(dir + "/unmoved.toml"));
  REQUIRE(unmoved.tuned.velocity == unmoved.space.controller(unmoved.space.decision(unmoved.space.baseline())).velocity);
  CHECK_FALSE(unmoved.heldout_same_estimator);
  CHECK(compare_with_baseline(unmoved).size() == 3);

  test::write_text(dir + "/exact.toml", test::short_tune_pendulum_study("exact", "[rig]\nvelocity = \"exact\"\n"));
  const TuneStudyResult ideal_velocities = short_tune(load_study(dir + "/exact.toml"));
  CHECK(ideal_velocities.tuned.velocity.kind == VelocityEstimate::exact);
  CHECK_FALSE(ideal_velocities.heldout_same_estimator);
}
