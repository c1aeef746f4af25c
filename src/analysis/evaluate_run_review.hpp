#pragma once
// What the report of an evaluate folder shows beyond its files: the scenario set the run
// evaluated, resolved from the copied study (docs/reports.md "evaluate").
// report/evaluate_run_report.cpp formats it with metrics.csv.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "analysis/run_folder.hpp"
#include "scenario/scenario_set.hpp"

namespace smctune {

struct EvaluateRunReview {
  nlohmann::json evaluate;   // evaluate.json, its "evaluations" and "scenario_set" checked
  ScenarioSet set;           // the set it names ("base": the study's own scenarios)
};

/// Reads dir/evaluate.json, checks dir/scenarios.csv against the plant's layout and resolves
/// the set. StudyError naming the file and the field or cell at fault.
EvaluateRunReview review_evaluate_run(const LoadedRun& run, const std::filesystem::path& dir);

}  // namespace smctune
