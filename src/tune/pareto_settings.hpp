#pragma once
// The [pareto] settings of a study (`smctune pareto`, tune/pareto_sweep.hpp):
//
//   [pareto]
//   speed = "settling_time_x1"             # an objective of objectives/objective_catalog
//   chattering = "chattering_tv"           # another one
//   weights = [0.1, 0.3, 0.5, 0.7, 0.9]    # at least 2, each in [0, 1]
#include <string>
#include <vector>

#include "util/rule_violation.hpp"

namespace smctune {

struct ParetoSettings {
  std::string speed = "settling_time_x1";
  std::string chattering = "chattering_tv";
  std::vector<double> weights;

  /// Keys: speed, chattering, weights.
  Validation Validate() const;
};

}  // namespace smctune
