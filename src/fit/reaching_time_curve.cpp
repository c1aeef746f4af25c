#include "fit/reaching_time_curve.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/reaching_time.hpp"

namespace smctune {

std::vector<double> log_grid(double lo, double hi, std::size_t n) {
  const auto refuse = [](const char* key, const char* expected, double got) {
    std::ostringstream message;
    message << key << ": expected " << expected << ", got " << got;
    throw std::invalid_argument(message.str());
  };
  if (!(lo > 0.0) || !std::isfinite(lo)) refuse("s0_min", "a positive finite number", lo);
  if (!(hi > lo) || !std::isfinite(hi)) refuse("s0_max", "a finite number > s0_min", hi);
  if (n < 2) refuse("points", "at least 2", static_cast<double>(n));
  std::vector<double> grid(n);
  const double a = std::log(lo), b = std::log(hi);
  for (std::size_t i = 0; i < n; ++i)
    grid[i] = std::exp(a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1));
  grid.front() = lo;  // exact ends, whatever exp(log(x)) rounds to
  grid.back() = hi;
  return grid;
}

ReachingTimeCurve exact_reaching_time_curve(LawKind law, const ReachingGains& gains,
                                            const std::vector<double>& s0_grid) {
  ReachingTimeCurve curve;
  curve.law = law;
  curve.s0 = s0_grid;
  curve.exact.reserve(s0_grid.size());
  for (double s0 : s0_grid) curve.exact.push_back(reaching_time_quadrature(law, gains, s0));
  curve.supremum = reaching_time_supremum(law, gains);
  return curve;
}

}  // namespace smctune
