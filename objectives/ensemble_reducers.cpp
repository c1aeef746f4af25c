#include "objectives/ensemble_reducers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace smctune {
namespace {

void require_values(std::span<const double> values, const char* what) {
  if (values.empty()) throw std::invalid_argument(std::string(what) + ": no values to reduce");
}

void sorted_copy(std::span<const double> values, std::vector<double>& scratch) {
  scratch.assign(values.begin(), values.end());
  std::sort(scratch.begin(), scratch.end());
}

}  // namespace

std::string to_string(const Aggregate& a) {
  char buf[64];
  switch (a.kind) {
    case AggregateKind::mean: return "mean";
    case AggregateKind::max: return "max";
    case AggregateKind::percentile: std::snprintf(buf, sizeof buf, "p%g", a.parameter); return buf;
    case AggregateKind::cvar: std::snprintf(buf, sizeof buf, "cvar%g", a.parameter); return buf;
  }
  return "?";
}

double mean_of(std::span<const double> values) {
  require_values(values, "mean");
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double max_of(std::span<const double> values) {
  require_values(values, "max");
  double m = values[0];
  for (double v : values) m = std::max(m, v);
  return m;
}

double percentile_of(std::span<const double> values, double q, std::vector<double>& scratch) {
  require_values(values, "percentile");
  if (!(q > 0.0 && q <= 100.0)) throw std::invalid_argument("percentile: q must lie in (0, 100]");
  sorted_copy(values, scratch);
  const double h = static_cast<double>(scratch.size() - 1) * q / 100.0;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= scratch.size()) return scratch.back();
  return scratch[lo] + (h - static_cast<double>(lo)) * (scratch[lo + 1] - scratch[lo]);
}

double cvar_of(std::span<const double> values, double alpha, std::vector<double>& scratch) {
  require_values(values, "cvar");
  if (!(alpha > 0.0 && alpha < 1.0)) throw std::invalid_argument("cvar: alpha must lie in (0, 1)");
  sorted_copy(values, scratch);
  const double n = static_cast<double>(scratch.size());
  // VaR = x_(ceil(alpha N)) with 1-based order statistics, at least x_(1).
  const double rank = std::ceil(alpha * n - 1e-12);
  const std::size_t k = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
  const double var = scratch[k];
  double excess = 0.0;
  for (double v : values) excess += std::max(v - var, 0.0);
  const double cvar = var + excess / ((1.0 - alpha) * n);
  // Rounding can push it a hair past the max; keep mean <= CVaR <= max exact.
  return std::min(cvar, scratch.back());
}

double success_rate(std::size_t failures, std::size_t count) {
  if (count == 0) throw std::invalid_argument("success rate: no scenarios");
  return static_cast<double>(count - failures) / static_cast<double>(count);
}

double aggregate(std::span<const double> values, const Aggregate& how, std::vector<double>& scratch) {
  switch (how.kind) {
    case AggregateKind::mean: return mean_of(values);
    case AggregateKind::max: return max_of(values);
    case AggregateKind::percentile: return percentile_of(values, how.parameter, scratch);
    case AggregateKind::cvar: return cvar_of(values, how.parameter, scratch);
  }
  return mean_of(values);
}

}  // namespace smctune
