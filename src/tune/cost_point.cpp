#include "tune/cost_point.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "tune/feasibility_ranking.hpp"
#include "util/study_error.hpp"

namespace smctune {

CostPoint evaluate_cost_point(const TuneProblem& problem, const std::vector<ResolvedLimit>& limits,
                              const TuningCost& cost, std::span<const double> y) {
  CostSample s = cost.evaluate(problem.space.controller(y));
  CostPoint point;
  point.cost = std::isfinite(s.cost) ? s.cost : problem.settings.nonfinite_cost;
  for (double& g : s.constraints) {
    if (!std::isfinite(g)) g = problem.settings.nonfinite_cost;
    point.violation += std::max(0.0, g);
  }
  point.constraints = std::move(s.constraints);
  point.feasible = point.violation <= 0.0;
  point.phi = limits.empty() ? point.cost : feasibility_first_value({point.cost, point.violation});
  return point;
}

void check_black_box_problem(const TuneProblem& problem, std::string_view who) {
  if (problem.space.has_equality_constraint())
    throw StudyError("[tune] constraint = \"equality\": " + std::string(who) +
                     " needs the continuity constraint eliminated (constraint = \"eliminate\")");
}

}  // namespace smctune
