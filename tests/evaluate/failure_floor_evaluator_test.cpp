// The failure-penalty floor in the evaluator: with zdot = exact the paper's gains are
// singular at the initial state for half of robust-pendulum's scenarios (the algebraic
// loop of z' is ill-posed there), so those runs stop at t = 0 having accumulated
// nothing. They must still score no better than any completed run, on every objective.
#include <catch2/catch.hpp>

#include <string>

#include "evaluate/evaluator.hpp"
#include "study/study.hpp"
#include "study/study_problems.hpp"

using namespace smctune;

TEST_CASE("a run singular at t = 0 never scores better than a completed run on any objective", "[evaluator][failure]") {
  Study study = load_study(std::string(SMCTUNE_SOURCE_DIR) + "/studies/robust-pendulum.toml");
  apply_override(study, "horizon=1");
  apply_override(study, "zdot=exact");
  const Evaluator evaluator(evaluation_inputs(study));
  const Evaluation e = evaluator.evaluate(evaluator.baseline_controller(), LawKind::pdprl);
  std::size_t at_start = 0, completed = 0;
  for (const ScenarioOutcome& s : e.scenarios) {
    if (s.failed && s.status == SimulationStatus::singular_control && s.t_end == 0.0) ++at_start;
    if (!s.failed) ++completed;
  }
  REQUIRE(at_start > 0);
  REQUIRE(completed > 0);
  const auto catalog = objective_catalog();
  for (std::size_t k = 0; k < objective_count; ++k) {
    double worst_completed = 0.0;
    for (const ScenarioOutcome& s : e.scenarios)
      if (!s.failed) worst_completed = std::max(worst_completed, s.values[k]);
    for (const ScenarioOutcome& s : e.scenarios)
      if (s.failed) {
        INFO(catalog[k].name);
        CHECK(s.values[k] >= worst_completed);
      }
  }
}
