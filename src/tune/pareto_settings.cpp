#include "tune/pareto_settings.hpp"

#include <sstream>

#include "objectives/objective_catalog.hpp"

namespace smctune {

Validation ParetoSettings::Validate() const {
  for (const auto& [key, name] : {std::pair{"speed", &speed}, std::pair{"chattering", &chattering}})
    if (!find_objective(*name))
      return RuleViolation{key, "an objective name of objectives/objective_catalog", '"' + *name + '"'};
  if (weights.empty()) return RuleViolation{"weights", "required", "nothing"};
  if (weights.size() < 2)
    return RuleViolation{"weights", "an array of at least 2 numbers in [0, 1]", std::to_string(weights.size()) + " weight"};
  for (double w : weights)
    if (!(w >= 0.0 && w <= 1.0)) {
      std::ostringstream os;
      os.precision(17);
      os << w;
      return RuleViolation{"weights", "0 <= weight <= 1", os.str()};
    }
  if (speed == chattering) return RuleViolation{"chattering", "an objective other than speed", chattering};
  return std::nullopt;
}

}  // namespace smctune
