#include "tune/pareto_settings.hpp"

#include <algorithm>
#include <sstream>

#include "objectives/objective_catalog.hpp"
#include "util/number_text.hpp"

namespace smctune {
namespace {

template <class T>
bool has_duplicates(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return std::adjacent_find(v.begin(), v.end()) != v.end();
}

}  // namespace

std::string_view to_string(ParetoMethod method) {
  switch (method) {
    case ParetoMethod::nsga2: return "nsga2";
    case ParetoMethod::moead: return "moead";
    case ParetoMethod::epsilon: return "epsilon";
    case ParetoMethod::weighted: return "weighted";
  }
  return "nsga2";
}

std::optional<ParetoMethod> parse_pareto_method(std::string_view name) {
  for (ParetoMethod m : {ParetoMethod::nsga2, ParetoMethod::moead, ParetoMethod::epsilon, ParetoMethod::weighted})
    if (to_string(m) == name) return m;
  return std::nullopt;
}

Validation ParetoSettings::Validate() const {
  for (const auto& [key, name] : {std::pair{"speed", &speed}, std::pair{"chattering", &chattering}})
    if (!find_objective(*name))
      return RuleViolation{key, "an objective name of objectives/objective_catalog", '"' + *name + '"'};
  if (speed == chattering) return RuleViolation{"chattering", "an objective other than speed", chattering};
  if (laws.empty()) return RuleViolation{"laws", "at least one of fprl, dprl, pdprl", "[]"};
  if (has_duplicates(laws)) return RuleViolation{"laws", "each law once", "a repeated law"};
  if (methods.empty()) return RuleViolation{"methods", "at least one of nsga2, moead, epsilon, weighted", "[]"};
  if (has_duplicates(methods)) return RuleViolation{"methods", "each method once", "a repeated method"};
  if (!(population >= 8 && population % 4 == 0 && population <= 10000))
    return RuleViolation{"population", "a multiple of 4 in [8, 10000] (NSGA-II's rule)", std::to_string(population)};
  if (!(epsilon_points >= 2 && epsilon_points <= 10000))
    return RuleViolation{"epsilon_points", "an integer in [2, 10000]", std::to_string(epsilon_points)};
  if (!(epsilon_margin >= 0.0 && epsilon_margin <= 0.5))
    return RuleViolation{"epsilon_margin", "a number in [0, 0.5] (a share of each requirement's limit)",
                         number_text(epsilon_margin)};
  const bool uses_weights = std::find(methods.begin(), methods.end(), ParetoMethod::weighted) != methods.end();
  if (uses_weights && weights.size() < 2)
    return RuleViolation{"weights", "an array of at least 2 numbers in [0, 1]", std::to_string(weights.size()) + " weight"};
  for (double w : weights)
    if (!(w >= 0.0 && w <= 1.0)) return RuleViolation{"weights", "0 <= weight <= 1", number_text(w)};
  // Each method needs a few evaluations to be itself: 2 NSGA-II/MOEA-D generations, two
  // anchors plus one evaluation per epsilon, one per weight.
  const long least = std::max<long>({2L * population, 2L * (epsilon_points + 8), static_cast<long>(2 * weights.size())});
  if (!(budget >= least && budget <= 100000000L))
    return RuleViolation{"budget", "an integer in [" + std::to_string(least) +
                                       ", 1e8] (two generations of the population, two evaluations per epsilon "
                                       "solve and anchor, two per weight)",
                         std::to_string(budget)};
  if (!reference) return RuleViolation{"reference", "required: [speed, chattering] in objective units, both > 0", "nothing"};
  for (double r : *reference)
    if (!(r > 0.0 && r < 1e300)) return RuleViolation{"reference", "both coordinates finite and > 0", number_text(r)};
  return std::nullopt;
}

}  // namespace smctune
