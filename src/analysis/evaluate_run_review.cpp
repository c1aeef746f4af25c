#include "analysis/evaluate_run_review.hpp"

#include <string>

#include "analysis/run_csv.hpp"
#include "analysis/run_file_reading.hpp"

namespace smctune {

EvaluateRunReview review_evaluate_run(const LoadedRun& run, const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "evaluate.json";
  EvaluateRunReview review;
  review.evaluate = read_run_json(file);
  required_field(review.evaluate, "evaluations", file);
  const std::string set_name = required_field(review.evaluate, "scenario_set", file).get<std::string>();
  parse_run_csv(read_run_text(dir / "scenarios.csv"), dir / "scenarios.csv", scenarios_csv_layout(run.study.plant));
  review.set = resolve_scenario_set(run.study, set_name == "base" ? std::string() : set_name);
  return review;
}

}  // namespace smctune
