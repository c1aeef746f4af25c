#include "scenario/scenario_set_spec.hpp"

#include <cmath>
#include <numbers>

namespace smctune {

std::string known_factors() {
  std::string s = "one of {";
  for (std::size_t i = 0; i < std::size(kFactors); ++i) s += (i ? ", " : "") + std::string(kFactors[i].name);
  return s + ", samples, seed}";
}

const FactorInfo* find_factor(std::string_view name) {
  for (const auto& f : kFactors)
    if (f.name == name) return &f;
  return nullptr;
}

// Domain of each numeric factor: returns the rule text when v breaks it.
std::optional<std::string> domain_problem(FactorKey key, double v) {
  switch (key) {
    case FactorKey::x1_deg:
      if (!(v > -90.0 && v < 90.0)) return "-90 < x1_deg < 90";
      break;
    case FactorKey::x1:
      if (!(v > -std::numbers::pi / 2 && v < std::numbers::pi / 2)) return "-pi/2 < x1 < pi/2";
      break;
    case FactorKey::x2:
    case FactorKey::x3:
    case FactorKey::x4:
      if (!std::isfinite(v)) return "finite";
      break;
    case FactorKey::g:
    case FactorKey::L:
    case FactorKey::m1:
    case FactorKey::m2:
    case FactorKey::Ts:
      if (!(v > 0.0) || !std::isfinite(v)) return "> 0";
      break;
    case FactorKey::disturbance_scale:
      if (!(v >= 0.0) || !std::isfinite(v)) return ">= 0";
      break;
    case FactorKey::disturbance:
    case FactorKey::rig: break;
  }
  return std::nullopt;
}

}  // namespace smctune
