// The review of a tune folder (analysis/tune_run_review.hpp): the best, median and worst
// scenario are picked by tuned.json's per-scenario values of the first cost term, and each
// re-simulated response gives, for that objective, exactly what the evaluator (scalar
// backend, an independent path through the scenario set) gives the same gains on the same
// scenario; a folder whose tuned.json does not fit the study is refused by name.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "analysis/tune_run_review.hpp"
#include "evaluate/evaluator.hpp"
#include "sim/controller_parameters.hpp"
#include "support/small_tune_study.hpp"
#include "util/study_error.hpp"

using namespace smctune;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// A tuned.json with every field the review requires; the first cost term is the TV of u
// (a settling time saturates at the 2 s horizon here), its per-scenario values
// `recorded` (scenario i: recorded[i]).
json tuned_document(const std::vector<double>& recorded) {
  json per_scenario = json::array();
  for (double v : recorded) per_scenario.push_back({{"objectives", {{"chattering_tv", v}}}, {"failed", false}});
  return {{"law", "pdprl"},
          {"status", "feasible"},
          {"termination", "max_evaluations"},
          {"evaluations", 4},
          {"evaluation_budget", 4},
          {"best_evaluation", 2},
          {"cost", 0.9},
          {"gains", {{"k2", 6.5}, {"lambda1", 3.0}}},
          {"baseline_gains", json::object()},
          {"searched", json::object()},
          {"settings", {{"scenario_set", "small"}, {"heldout_set", "small"}}},
          {"stages", json::array()},
          {"comparison", json::array()},
          {"tuning_set", {{"terms", {{{"objective", "chattering_tv"}}}}, {"per_scenario", per_scenario}}},
          {"residuals", json::object()}};
}

// A folder with `tuned` and the two CSVs the review checks (headers only, as the
// writers' layouts have them; `history` replaces history.csv's text).
fs::path folder_with(const json& tuned, const std::string& history = "evaluation,stage,algorithm,cost,violation,best_cost\n") {
  const fs::path dir = fs::temp_directory_path() / ("smctune-tune-review-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "tuned.json") << tuned.dump(2);
  std::ofstream(dir / "history.csv") << history;
  std::ofstream(dir / "comparison.csv")
      << "set,role,kind,metric,aggregate,direction,unit,Ts,baseline,tuned,limit,relative_improvement,baseline_margin,"
         "tuned_margin,tuned_holds\n";
  return dir;
}

// The small tuning study with a set of four scenarios (x1(0) and disturbance zipped).
LoadedRun small_run() {
  std::string text = test::small_tune_study(4, 0);
  const std::string axes = "x1_deg = [-30.0, 20.0]\ndisturbance = [\"none\", \"sine\"]";
  REQUIRE(text.find(axes) != std::string::npos);
  text.replace(text.find(axes), axes.size(),
               "x1_deg = [-30.0, 20.0, -10.0, 5.0]\ndisturbance = [\"none\", \"sine\", \"sine\", \"none\"]");
  LoadedRun run;
  run.study = parse_study(text, "small.toml");
  return run;
}

}  // namespace

TEST_CASE("tune review: picks by the recorded values, responses equal the evaluator's", "[analysis]") {
  const LoadedRun run = small_run();
  const fs::path dir = folder_with(tuned_document({3.0, 1.0, 4.0, 2.0}));
  const TuneRunReview review = review_tune_run(run, dir);
  fs::remove_all(dir);

  REQUIRE(review.tuning_set.scenarios.size() == 4);
  CHECK_FALSE(review.heldout_set);  // the held-out set is the tuning set
  CHECK(review.ranking == "chattering_tv");
  REQUIRE(review.responses.size() == 3);
  // Sorted recorded values 1, 2, 3, 4 at scenarios 1, 3, 0, 2: best 1, median (index
  // (4 - 1) / 2 of the order) 3, worst 2.
  CHECK(review.responses[0].role == "best");
  CHECK(review.responses[0].index == 1);
  CHECK(review.responses[1].role == "median");
  CHECK(review.responses[1].index == 3);
  CHECK(review.responses[2].role == "worst");
  CHECK(review.responses[2].index == 2);
  CHECK(review.responses[2].recorded == 4.0);

  // The same gains through the evaluator, scalar backend.
  EvaluationInputs inputs = evaluation_inputs(run.study, "small");
  inputs.backend.backend = EvaluatorBackend::scalar;
  const Evaluator evaluator(inputs);
  ControllerSpec tuned = run.study.controller;
  controller_parameter(tuned, "k2") = 6.5;
  controller_parameter(tuned, "lambda1") = 3.0;
  const Evaluation with_tuned = evaluator.evaluate(tuned, LawKind::pdprl);
  const Evaluation with_baseline = evaluator.evaluate(run.study.controller, LawKind::pdprl);
  const std::size_t tv = *find_objective("chattering_tv");
  for (const TuneResponse& r : review.responses) {
    INFO(r.role);
    CHECK(r.tuned_value == with_tuned.scenarios[r.index].values[tv]);
    CHECK(r.baseline_value == with_baseline.scenarios[r.index].values[tv]);
    CHECK(r.tuned_value != r.baseline_value);  // the gains differ, so do the runs
    // Recorded every 20 ms (Ts = 1 ms), from t = 0.
    REQUIRE(r.tuned.trajectory.size() > 2);
    CHECK(r.tuned.trajectory[0].t == 0.0);
    CHECK(std::abs(r.tuned.trajectory[1].t - 0.02) < 1e-12);
  }
}

TEST_CASE("tune review: a tuned.json that does not fit the study is refused by name", "[analysis]") {
  const LoadedRun run = small_run();
  const auto refused = [&](json tuned, const std::string& message) {
    const fs::path dir = folder_with(tuned);
    CHECK_THROWS_WITH(review_tune_run(run, dir), Catch::Contains(message));
    fs::remove_all(dir);
  };
  refused(tuned_document({1.0, 2.0, 3.0}), "tuning_set.per_scenario has 3 entries, the study's set 'small' 4");
  json law = tuned_document({1.0, 2.0, 3.0, 4.0});
  law["law"] = "smc";
  refused(law, "unknown law 'smc'");
  json gain = tuned_document({1.0, 2.0, 3.0, 4.0});
  gain["gains"]["k2"] = -5.0;
  refused(gain, "key 'gains.k2': rule");
  json missing = tuned_document({1.0, 2.0, 3.0, 4.0});
  missing.erase("residuals");
  refused(missing, "tuned.json: corrupt: no 'residuals'");
  {  // A history.csv of another layout: refused by name before anything is simulated.
    const fs::path dir = folder_with(tuned_document({1.0, 2.0, 3.0, 4.0}), "evaluation,cost\n");
    CHECK_THROWS_WITH(review_tune_run(run, dir), Catch::Contains("history.csv:1: corrupt: rule the header"));
    fs::remove_all(dir);
  }
  json objective = tuned_document({1.0, 2.0, 3.0, 4.0});
  objective["tuning_set"]["terms"][0]["objective"] = "happiness";
  refused(objective, "unknown objective 'happiness'");
}
