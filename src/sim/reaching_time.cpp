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

void ReachingSimulationOptions::validate() const {
  using reaching_time_detail::throw_invalid;
  if (!(eta > 0.0 && eta <= 0.1)) throw_invalid("eta", "a number in (0, 0.1]", eta);
  if (!(h_max > 0.0) || !std::isfinite(h_max)) throw_invalid("h_max", "a positive finite step", h_max);
  if (!(threshold > 0.0) || !std::isfinite(threshold))
    throw_invalid("threshold", "a positive finite number", threshold);
  if (max_steps == 0) throw_invalid("max_steps", "at least 1", 0.0);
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
