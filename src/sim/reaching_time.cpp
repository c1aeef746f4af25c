#include "sim/reaching_time.hpp"

#include "util/argument_error.hpp"

#include <sstream>
#include <stdexcept>

namespace smctune {

namespace reaching_time_detail {

void throw_invalid(const std::string& key, const std::string& expected, double got) {
  throw_invalid_argument(key, expected, got);
}

}  // namespace reaching_time_detail

Validation ReachingSimulationOptions::Validate() const {
  if (!(eta > 0.0 && eta <= 0.1)) return RuleViolation{"eta", "a number in (0, 0.1]", number_text(eta)};
  if (!(h_max > 0.0) || !std::isfinite(h_max)) return RuleViolation{"h_max", "a positive finite step", number_text(h_max)};
  if (!(threshold > 0.0) || !std::isfinite(threshold))
    return RuleViolation{"threshold", "a positive finite number", number_text(threshold)};
  if (max_steps == 0) return RuleViolation{"max_steps", "at least 1", "0"};
  return std::nullopt;
}

double reaching_time_quadrature(LawKind kind, const ReachingGains& gains, double s0) {
  return with_reaching_law(kind, gains, [s0](const auto& law) { return reaching_time_quadrature(law, s0); });
}

std::optional<double> reaching_time_supremum(LawKind kind, const ReachingGains& gains) {
  return with_reaching_law(kind, gains, [](const auto& law) { return reaching_time_supremum(law); });
}

double reaching_time_simulated(LawKind kind, const ReachingGains& gains, double s0,
                               const ReachingSimulationOptions& options) {
  return with_reaching_law(kind, gains,
                           [&](const auto& law) { return reaching_time_simulated(law, s0, options); });
}

ReachingTimeReport reaching_time_report(LawKind kind, const ReachingGains& gains, double s0,
                                        const ReachingSimulationOptions& options) {
  return with_reaching_law(kind, gains, [&](const auto& law) {
    ReachingTimeReport report;
    report.law = kind;
    report.s0 = s0;
    report.exact = reaching_time_quadrature(law, s0);
    report.simulated = reaching_time_simulated(law, s0, options);
    report.sup = reaching_time_supremum(law);
    return report;
  });
}

}  // namespace smctune
