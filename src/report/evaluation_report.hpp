#pragma once
// Outputs of an evaluation: metrics.csv (one row per law and scenario), a JSON document
// and the text table of `smctune evaluate`. Numbers with 17 significant digits, so the
// files are byte-identical whenever the Evaluations are.
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "evaluate/evaluator.hpp"

namespace smctune {

/// Columns: law, scenario, status, failed, then every objective in catalogue order.
std::string metrics_csv(std::span<const Evaluation> evaluations);

/// {"law", "cost", "failures", "success_rate", "scenarios", "aggregated": {objective:
/// {mean, max, p90, cvar90}}, "terms": [{objective, aggregate, weight, scale, value}]}.
/// `cost`: the evaluator's weighted cost (its terms), `set`: the scenarios it ran.
nlohmann::json evaluation_to_json(const Evaluation& evaluation, const WeightedCost& cost, const ScenarioSet& set);

/// Objectives as rows, laws as columns ("mean / max"), then cost and failures.
std::string evaluation_table(std::span<const Evaluation> evaluations, const WeightedCost& cost);

/// Writes scenarios.csv and metrics.csv into `directory` (atomically).
void write_evaluation_files(const std::string& directory, const ScenarioSet& set, std::span<const Evaluation> evaluations);

}  // namespace smctune
