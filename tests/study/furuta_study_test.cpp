// The third built-in plant end to end: studies/tune-furuta.toml reads, its scenario axes
// vary the rotary pendulum's own parameters, and the committed tuned gains
// (results/tune-furuta/tuned.json) balance it on the study's rig on both backends, where
// the paper's gains (the baseline) do not.
#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "evaluate/evaluator.hpp"
#include "objectives/objective_catalog.hpp"
#include "sim/controller_parameters.hpp"
#include "sim/plant_registry.hpp"
#include "study/study.hpp"

using namespace smctune;

namespace {

Evaluation evaluate_on(const Study& study, EvaluatorBackend backend, const ControllerSpec* gains) {
  EvaluationInputs inputs = evaluation_inputs(study, "tuning");
  inputs.backend.backend = backend;
  const Evaluator evaluator(inputs);
  return evaluator.evaluate(gains ? *gains : evaluator.baseline_controller(), LawKind::pdprl);
}

}  // namespace

TEST_CASE("tune-furuta: the committed gains balance the rotary pendulum on the rig, on both backends",
          "[plant][furuta]") {
  const Study study = load_study(SMCTUNE_SOURCE_DIR "/studies/tune-furuta.toml");
  REQUIRE(registered_plant(study.plant.type).name == "furuta_pendulum");
  const ScenarioSet set = resolve_scenario_set(study, "tuning");
  REQUIRE(set.scenarios.size() == 48);
  CHECK(plant_parameter(set.scenarios.front().plant, "Jr") == Approx(0.005 * 0.7));  // Jr is an axis
  CHECK(plant_parameter(set.scenarios.back().plant, "Jr") == Approx(0.005 * 1.3));

  std::ifstream in(SMCTUNE_SOURCE_DIR "/results/tune-furuta/tuned.json");
  const nlohmann::json tuned = nlohmann::json::parse(in);
  ControllerSpec gains = study.controller;
  gains.law = LawKind::pdprl;
  for (const auto& [name, value] : tuned.at("gains").items())
    if (is_tunable_controller_parameter(name)) controller_parameter(gains, name) = value.get<double>();

  const std::size_t final_x1 = *find_objective("final_abs_x1");
  for (EvaluatorBackend backend : {EvaluatorBackend::batch, EvaluatorBackend::scalar}) {
    const Evaluation e = evaluate_on(study, backend, &gains);
    CHECK(e.failures == 0);
    double worst = 0.0;
    for (const ScenarioOutcome& s : e.scenarios) worst = std::max(worst, s.values[final_x1]);
    INFO("backend " << (backend == EvaluatorBackend::batch ? "batch" : "scalar"));
    CHECK(worst <= 0.0174533);  // the study's requirement: upright within 1 deg at the horizon
  }
  // The paper's cart-pendulum gains let it fall (the reason the study exists).
  CHECK(evaluate_on(study, EvaluatorBackend::batch, nullptr).failures > 0);
}
