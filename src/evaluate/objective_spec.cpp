#include "evaluate/objective_spec.hpp"

#include "objectives/objective_catalog.hpp"

namespace smctune {

WeightedCost ObjectiveSpec::default_cost() {
  WeightedCost cost;
  cost.terms.push_back(CostTerm{*find_objective("settling_time_x1"), 1.0, Aggregate{}, 1.0, false});
  return cost;
}

}  // namespace smctune
