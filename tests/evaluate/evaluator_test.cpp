// The evaluator: byte-identical results at 1, 2 and 4 threads; a forced divergence gets
// the documented finite penalty and is counted; "baseline" scales make the study's own
// gains score the sum of the weights; the tuner-facing API evaluates other gains.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <tbb/global_control.h>

#include "report/evaluation_report.hpp"
#include "evaluate/evaluator.hpp"
#include "study/study.hpp"

using namespace smctune;

namespace {

Study robust_study(double horizon) {
  Study study = load_study(std::string(SMCTUNE_SOURCE_DIR) + "/studies/robust-pendulum.toml");
  apply_override(study, "horizon=" + std::to_string(horizon));
  return study;
}

std::string fingerprint(const Evaluator& evaluator, const std::vector<Evaluation>& evaluations) {
  std::string s = metrics_csv(evaluations);
  for (const Evaluation& e : evaluations) s += evaluation_to_json(e, evaluator.cost(), evaluator.scenario_set()).dump();
  return s;
}

}  // namespace

TEST_CASE("same study at 1, 2 and 4 threads: byte-identical aggregated and per-scenario results", "[evaluator]") {
  const Study study = robust_study(1.5);
  const Evaluator evaluator(evaluation_inputs(study));
  REQUIRE(evaluator.scenario_set().scenarios.size() >= 64);
  std::vector<std::string> prints;
  for (int threads : {1, 2, 4}) {
    tbb::global_control control(tbb::global_control::max_allowed_parallelism, threads);
    std::vector<Evaluation> evaluations;
    for (LawKind law : {LawKind::fprl, LawKind::pdprl})
      evaluations.push_back(evaluator.evaluate(evaluator.baseline_controller(), law));
    prints.push_back(fingerprint(evaluator, evaluations));
  }
  CHECK(prints[0] == prints[1]);
  CHECK(prints[0] == prints[2]);
}

TEST_CASE("a forced divergence gets the documented finite penalty and a failure count", "[evaluator][failure]") {
  Study study = robust_study(2.0);
  const Evaluator evaluator(evaluation_inputs(study));
  ControllerSpec weak = evaluator.baseline_controller();
  weak.u_max = 1e-3;  // far too little force: every pendulum falls
  const Evaluation e = evaluator.evaluate(weak, LawKind::pdprl);
  const std::size_t n = evaluator.scenario_set().scenarios.size();
  CHECK(e.failures == n);
  CHECK(e.success_rate == 0.0);
  CHECK(std::isfinite(e.cost));
  const auto settling = *find_objective("settling_time_x1");
  for (const ScenarioOutcome& s : e.scenarios) {
    CHECK(s.failed);
    CHECK(s.status == SimulationStatus::fell);
    for (double v : s.values) CHECK(std::isfinite(v));
    CHECK(s.values[settling] == 2 * study.simulation.horizon);  // 2 T
  }
  // Cost = sum_j w_j A_j / s_j + w_fail: recompute from the terms.
  double expected = evaluator.cost().failure_weight;
  for (std::size_t j = 0; j < evaluator.cost().terms.size(); ++j)
    expected += evaluator.cost().terms[j].weight * e.term_values[j] / e.term_scales[j];
  CHECK(e.cost == Approx(expected).epsilon(1e-12));
  CHECK(e.cost > evaluator.evaluate_baseline(LawKind::pdprl).cost);

  // A NaN-producing controller (gains that overflow) is also finite and counted.
  ControllerSpec wild = evaluator.baseline_controller();
  wild.gains.k = 1e300;
  wild.gains.k1 = 1e300;
  const Evaluation w = evaluator.evaluate(wild, LawKind::dprl);
  CHECK(std::isfinite(w.cost));
  CHECK(w.failures > 0);
}

TEST_CASE("baseline scales: the study's gains score the sum of weights, others differ", "[evaluator]") {
  const Study study = robust_study(3.0);
  const Evaluator evaluator(evaluation_inputs(study));
  const Evaluation base = evaluator.evaluate_baseline(LawKind::pdprl);
  double weights = 0.0;
  for (const CostTerm& t : evaluator.cost().terms) weights += t.weight;
  CHECK(base.cost == Approx(weights + evaluator.cost().failure_weight * static_cast<double>(base.failures) /
                                          static_cast<double>(base.scenarios.size())));
  // The cached baseline equals a fresh evaluation of the same gains.
  const Evaluation again = evaluator.evaluate(evaluator.baseline_controller(), LawKind::pdprl);
  CHECK(again.cost == base.cost);
  ControllerSpec other = evaluator.baseline_controller();
  other.surfaces.lambda1 = 8.0;
  CHECK(evaluator.evaluate(other, LawKind::pdprl).cost != base.cost);
  // Every aggregate is consistent: max >= cvar90 >= mean, p90 <= max.
  for (const ObjectiveAggregates& a : base.aggregated) {
    CHECK(a.max >= a.cvar90);
    CHECK(a.cvar90 >= a.mean * (1 - 1e-12));
    CHECK(a.p90 <= a.max);
  }
}
