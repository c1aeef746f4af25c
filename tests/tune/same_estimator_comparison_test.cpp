// The held-out comparison against the baseline gains behind the tuned velocity estimator
// (tune/tune_study.hpp, role "heldout_same_estimator"): present exactly when the search
// changed a setting the rig's estimator reads (tau of a filtered difference), absent when
// nothing it reads moved (tau unmoved; tau moved under `exact`, `difference` or `levant`
// velocities). Its baseline is the search space's baseline gains with the tuned
// estimator, which an evaluator built from a study whose [rig] sets the tuned tau gives
// bit for bit; its tuned side is the held-out set's (not the tuning set's); its limits are
// resolved on its own baseline. The shipped study's rig, search space and requirements on
// a 1 s horizon, 2 tuning and 2 other held-out scenarios, 12 CMA-ES evaluations (its
// first generation draws every coordinate anew) or 8 COBYLA ones (its first steps move
// one coordinate each, tau last: not reached).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstring>
#include <string>

#include "objectives/objective_catalog.hpp"
#include "study/study.hpp"
#include "study/study_problems.hpp"
#include "support/cli_runner.hpp"
#include "support/short_tune_pendulum_study.hpp"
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

// tests/support/short_tune_pendulum_study.hpp's two-set study, written to dir/name.toml.
std::string short_study(const std::string& dir, const std::string& name, const std::string& stage,
                        const std::string& extra = "") {
  const std::string path = dir + "/" + name + ".toml";
  test::write_text(path, test::two_set_tune_pendulum_study(name, stage, extra));
  return path;
}

const std::string cmaes = "[[tune.stage]]\nalgorithm = \"cmaes\"\nmax_evaluations = 12\n";
const std::string cobyla = "[[tune.stage]]\nalgorithm = \"LN_COBYLA\"\nmax_evaluations = 8\ninitial_step = 0.1\n";

ControllerSpec baseline_of(const TuneStudyResult& r) { return r.space.controller(r.space.decision(r.space.baseline())); }

double requirement_baseline(const SetChange& s, const std::string& label) {
  for (const RequirementChange& q : s.requirements)
    if (q.tuned.limit.label() == label) return q.baseline.value;
  FAIL("no requirement " << label);
  return 0.0;
}

}  // namespace

TEST_CASE("the held-out set against the baseline gains behind the tuned velocity estimator", "[tune][estimator]") {
  const std::string dir = test::temporary_directory("same-estimator");
  const Study study = load_study(short_study(dir, "moved", cmaes));
  const TuneStudyResult r = tune_study(tune_problem(study), {});
  const ControllerSpec baseline = baseline_of(r);
  REQUIRE(r.heldout);
  REQUIRE(r.tuned.velocity.kind == VelocityEstimate::filtered_difference);
  REQUIRE(r.tuned.velocity.tau != baseline.velocity.tau);
  REQUIRE(r.heldout_same_estimator);
  REQUIRE(r.same_estimator_baseline);
  CHECK(r.moved_estimator_keys == std::vector<std::string>{"velocity_tau"});
  const SetComparison& c = *r.heldout_same_estimator;
  CHECK(c.role == "heldout_same_estimator");

  // Its baseline: the baseline gains, the tuned estimator, nothing else changed.
  ControllerSpec expected = baseline;
  expected.velocity = r.tuned.velocity;
  CHECK(r.same_estimator_baseline->gains.k == expected.gains.k);
  CHECK(r.same_estimator_baseline->surfaces.lambda1 == expected.surfaces.lambda1);
  CHECK(r.same_estimator_baseline->velocity == r.tuned.velocity);

  // The same evaluation from a study whose rig has the tuned tau, through its own evaluator
  // of the held-out set.
  Study with_tau = study;
  apply_override(with_tau, "velocity_tau=" + exact_text(r.tuned.velocity.tau));
  const Evaluator evaluator(evaluation_inputs(with_tau, "other"));
  ControllerSpec paper_behind_tuned_filter = baseline;
  paper_behind_tuned_filter.velocity = evaluator.baseline_controller().velocity;
  REQUIRE(paper_behind_tuned_filter.velocity == r.tuned.velocity);
  const Evaluation independent = evaluator.evaluate(paper_behind_tuned_filter, LawKind::pdprl);
  // (Not the cost: its "baseline" scales are each evaluator's own baseline's.)
  CHECK(independent.failures == c.baseline.failures);
  REQUIRE(independent.aggregated.size() == c.baseline.aggregated.size());
  for (std::size_t k = 0; k < independent.aggregated.size(); ++k) {
    INFO("objective " << k);
    CHECK(same_bits(independent.aggregated[k].mean, c.baseline.aggregated[k].mean));
  }

  // Its tuned side is the held-out set's (the tuning set differs), its limits are resolved
  // on its own baseline: chattering 0.45 x that baseline's, not the 5 ms baseline's.
  const auto changes = compare_with_baseline(r);
  REQUIRE(changes.size() == 4);
  CHECK(changes[0].set == "tiny");
  CHECK(changes[1].set == "other");
  CHECK(changes[3].set == "other");
  CHECK(changes[3].role == "heldout_same_estimator");
  CHECK(same_bits(c.tuned.cost, r.heldout->tuned.cost));
  CHECK_FALSE(same_bits(c.tuned.cost, r.tuning.tuned.cost));
  const std::string chattering = "chattering_energy mean <= 0.45 x baseline";
  const double behind_tuned = requirement_baseline(changes[3], chattering);
  const double behind_reference = requirement_baseline(changes[1], chattering);
  const std::size_t k_chattering = *find_objective("chattering_energy");
  CHECK(same_bits(behind_tuned, c.baseline.aggregated[k_chattering].mean));
  CHECK(same_bits(behind_reference, r.heldout->baseline.aggregated[k_chattering].mean));
  CHECK(behind_tuned != behind_reference);
  for (const RequirementChange& q : changes[3].requirements)
    if (q.tuned.limit.label() == chattering) CHECK(q.tuned.limit.limit == Approx(0.45 * behind_tuned).epsilon(1e-12));
}

TEST_CASE("no estimator comparison where nothing the estimator reads moved", "[tune][estimator]") {
  const std::string dir = test::temporary_directory("same-estimator-none");
  SECTION("tau not moved") {
    const TuneStudyResult r = tune_study(tune_problem(load_study(short_study(dir, "unmoved", cobyla))), {});
    REQUIRE(r.tuned.velocity == baseline_of(r).velocity);
    CHECK_FALSE(r.heldout_same_estimator);
    CHECK(r.moved_estimator_keys.empty());
    CHECK(compare_with_baseline(r).size() == 3);
  }
  for (const char* velocity : {"exact", "difference", "levant"}) {
    DYNAMIC_SECTION("tau moved under " << velocity << " velocities") {
      const std::string extra = std::string("[rig]\nvelocity = \"") + velocity + "\"\n";
      const TuneStudyResult r =
          tune_study(tune_problem(load_study(short_study(dir, std::string("moved-") + velocity, cmaes, extra))), {});
      REQUIRE(r.tuned.velocity.tau != baseline_of(r).velocity.tau);
      CHECK_FALSE(r.heldout_same_estimator);
      CHECK(r.moved_estimator_keys.empty());
    }
  }
}
