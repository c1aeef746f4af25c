#include "sim/reach_settings.hpp"

#include <cmath>
#include <sstream>

namespace smctune {
namespace {

std::string text(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

}  // namespace

Validation ReachSettings::Validate() const {
  if (s0.empty()) return RuleViolation{"s0", "expected a non-empty array of finite numbers", "[]"};
  for (double v : s0)
    if (!std::isfinite(v)) return RuleViolation{"s0", "finite s0", text(v)};
  if (!(simulation.eta > 0.0 && simulation.eta <= 0.1)) return RuleViolation{"eta", "0 < eta <= 0.1", text(simulation.eta)};
  if (!(simulation.h_max > 0.0) || !std::isfinite(simulation.h_max))
    return RuleViolation{"h_max", "h_max > 0 (s)", text(simulation.h_max)};
  if (!(simulation.threshold > 0.0) || !std::isfinite(simulation.threshold))
    return RuleViolation{"threshold", "threshold > 0", text(simulation.threshold)};
  return std::nullopt;
}

}  // namespace smctune
