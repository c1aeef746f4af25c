#include "report/cost_output.hpp"

#include <string>

namespace smctune {

nlohmann::json cost_problem_json(const TuneProblem& problem, const TuningCost& cost) {
  nlohmann::json coordinates = nlohmann::json::array();
  for (const SpaceCoordinate& c : problem.space.coordinates())
    coordinates.push_back({{"name", c.name}, {"lower", c.lower}, {"upper", c.upper}, {"log", c.log_scale}});
  return {{"dimension", problem.space.dimension()},
          {"coordinates", coordinates},
          {"baseline", problem.space.decision(problem.space.baseline())},
          {"law", std::string(to_string(problem.settings.law))},
          {"scenario_set", problem.tuning->scenario_set().name},
          {"scenarios", problem.tuning->scenario_set().scenarios.size()},
          {"constraints", cost.constraint_names}};
}

nlohmann::json cost_point_json(const CostPoint& point) {
  return {{"cost", point.cost},
          {"violation", point.violation},
          {"feasible", point.feasible},
          {"phi", point.phi},
          {"constraints", point.constraints}};
}

}  // namespace smctune
