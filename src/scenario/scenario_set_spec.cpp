#include "scenario/scenario_set_spec.hpp"

#include "sim/plant_registry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace smctune {

std::string known_factors() {
  // The state factors, the plant parameters of every registered type, then the others.
  std::vector<std::string> names;
  for (const auto& f : kFactors) {
    if (f.key == FactorKey::Ts)
      for (const std::string& type : plant_type_names())
        for (const PlantParameter& p : registered_plant(*find_plant_type(type)).parameters)
          if (std::find(names.begin(), names.end(), p.name) == names.end()) names.emplace_back(p.name);
    names.emplace_back(f.name);
  }
  std::string s = "one of {";
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s + ", samples, seed}";
}

const FactorInfo* find_factor(std::string_view name) {
  for (const auto& f : kFactors)
    if (f.name == name) return &f;
  if (is_plant_parameter_of_any_type(name)) return &kPlantParameterFactor;
  return nullptr;
}

Validation factor_domain_violation(const FactorInfo& factor, double v) {
  const auto broken = [&](const char* rule) { return RuleViolation{std::string(factor.name), rule, number_text(v)}; };
  switch (factor.key) {
    // The initial angle: [initial]'s rules, their text from util/rule_violation.hpp.
    case FactorKey::x1_deg: return rule_between("x1_deg", v, -90.0, 90.0);
    case FactorKey::x1: return rule_between("x1", v, -std::numbers::pi / 2, std::numbers::pi / 2);
    case FactorKey::x2:
    case FactorKey::x3:
    case FactorKey::x4:
      if (!std::isfinite(v)) return broken("finite");
      break;
    case FactorKey::plant_parameter:  // finite here; the type's own rules once a set is resolved
      if (!std::isfinite(v)) return broken("finite");
      break;
    case FactorKey::Ts:
      if (!(v > 0.0) || !std::isfinite(v)) return broken("> 0");
      break;
    case FactorKey::disturbance_scale:
      if (!(v >= 0.0) || !std::isfinite(v)) return broken(">= 0");
      break;
    case FactorKey::disturbance:
    case FactorKey::rig: break;
  }
  return std::nullopt;
}

}  // namespace smctune
