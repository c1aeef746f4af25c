#include "analysis/tune_run_review.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "analysis/run_csv.hpp"
#include "analysis/run_file_reading.hpp"
#include "analysis/run_gains_check.hpp"
#include "objectives/failure_penalty.hpp"
#include "objectives/objective_catalog.hpp"
#include "sim/controller_parameters.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

ControllerSpec controller_from_json(const Study& study, const json& gains, LawKind law, const fs::path& file) {
  ControllerSpec c = study.controller;
  c.law = law;
  for (const auto& [name, value] : gains.items()) {
    if (!value.is_number()) throw StudyError(file.string() + ": gain '" + name + "' is not a number");
    try {
      controller_parameter(c, name) = value.get<double>();
    } catch (const std::invalid_argument&) {
      throw StudyError(file.string() + ": unknown gain '" + name + "'");
    }
  }
  return c;
}

// The run of one scenario as the evaluator makes it (true plant of the scenario, the
// controller on the nominal model, the study's metric settings), every 20 ms recorded.
SimulationResult rerun(const Study& study, const ControllerSpec& controller, const Scenario& scenario) {
  ClosedLoopSpec spec = study.closed_loop(controller.law);
  spec.controller = controller;
  spec = scenario_closed_loop(spec, scenario);
  spec.model = study.plant;
  spec.options.metrics = study.objective.metrics;
  spec.options.record_every = std::max(1, static_cast<int>(std::lround(0.02 / scenario.Ts)));
  return simulate(spec);
}

// The best, median and worst scenario of the tuning set by the ranking objective of
// tuned.json's per-scenario values, each re-simulated with both gain sets.
std::vector<TuneResponse> responses(const Study& study, const TuneRunReview& review, const fs::path& file) {
  const json& t = review.tuned;
  const ScenarioSet& set = review.tuning_set;
  const json& per_scenario = required_field(t["tuning_set"], "per_scenario", file);
  if (per_scenario.size() != set.scenarios.size())
    throw StudyError(file.string() + ": tuning_set.per_scenario has " + std::to_string(per_scenario.size()) +
                     " entries, the study's set '" + set.name + "' " + std::to_string(set.scenarios.size()));
  const auto ranking_index = find_objective(review.ranking);
  if (!ranking_index) throw StudyError(file.string() + ": unknown objective '" + review.ranking + "'");
  std::vector<std::size_t> order(set.scenarios.size());
  std::iota(order.begin(), order.end(), 0);
  const auto value_of = [&](std::size_t i) { return per_scenario[i]["objectives"][review.ranking].get<double>(); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return value_of(a) < value_of(b); });
  const std::pair<const char*, std::size_t> picks[] = {
      {"best", order.front()}, {"median", order[(order.size() - 1) / 2]}, {"worst", order.back()}};
  const ControllerSpec tuned = controller_from_json(study, t["gains"], review.law, file);
  const ControllerSpec baseline = controller_from_json(study, t["baseline_gains"], review.law, file);
  const auto value = [&](const SimulationResult& r) { return objective_values(clamp_to_finite(r.metrics))[*ranking_index]; };
  std::vector<TuneResponse> out;
  for (const auto& [role, index] : picks) {
    TuneResponse r{role, index, value_of(index), per_scenario[index].value("failed", false), {}, {}, 0.0, 0.0};
    r.tuned = rerun(study, tuned, set.scenarios[index]);
    r.baseline = rerun(study, baseline, set.scenarios[index]);
    r.tuned_value = value(r.tuned);
    r.baseline_value = value(r.baseline);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

TuneRunReview review_tune_run(const LoadedRun& run, const fs::path& dir) {
  const fs::path file = dir / "tuned.json";
  TuneRunReview review;
  review.tuned = read_run_json(file);
  const json& t = review.tuned;
  for (const char* key : {"law", "status", "termination", "evaluations", "evaluation_budget", "best_evaluation", "cost",
                          "gains", "baseline_gains", "searched", "settings", "stages", "comparison", "tuning_set",
                          "residuals"})
    required_field(t, key, file);
  // The gains by the rules of a study file (a k of -5 is refused, as in the study).
  check_gains_json(t["gains"], "gains", file);
  check_gains_json(t["baseline_gains"], "baseline_gains", file);
  // The run's CSVs by their layouts, before anything is simulated (the report checks
  // history.csv's rows against the evaluations and shows it).
  read_checked_run_csv(dir / "history.csv");
  read_checked_run_csv(dir / "comparison.csv");
  const auto law = parse_law_kind(t["law"].get<std::string>());
  if (!law) throw StudyError(file.string() + ": unknown law '" + t["law"].get<std::string>() + "'");
  review.law = *law;
  const json& settings = t["settings"];
  review.tuning_set = resolve_scenario_set(run.study, settings.value("scenario_set", std::string()));
  const std::string heldout = settings.value("heldout_set", std::string());
  if (!heldout.empty() && heldout != review.tuning_set.name) review.heldout_set = resolve_scenario_set(run.study, heldout);
  const json& terms = required_field(t["tuning_set"], "terms", file);
  review.ranking = terms.empty() ? std::string("settling_time_x1") : terms[0]["objective"].get<std::string>();
  review.responses = responses(run.study, review, file);
  return review;
}

}  // namespace smctune
