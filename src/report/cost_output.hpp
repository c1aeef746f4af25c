#pragma once
// The JSON of `smctune cost` (docs/cli.md "cost"), shared with the Python module's cost
// callable (docs/python.md) so that both describe the problem and answer a point with the
// same fields and numbers.
#include <nlohmann/json.hpp>

#include "tune/cost_point.hpp"
#include "tune/tune_study.hpp"
#include "tune/tuning_cost.hpp"

namespace smctune {

/// stdout line 1: {"dimension": n, "coordinates": [{"name", "lower", "upper", "log"}...],
/// "baseline": [the study's gains in the unit box], "law", "scenario_set", "scenarios",
/// "constraints": [names]}.
nlohmann::json cost_problem_json(const TuneProblem& problem, const TuningCost& cost);

/// One answer: {"cost", "violation", "feasible", "phi", "constraints": [g_i]}.
nlohmann::json cost_point_json(const CostPoint& point);

}  // namespace smctune
