#include "objectives/failure_penalty.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "objectives/objective_catalog.hpp"

namespace smctune {
namespace {

double clean(double v) { return std::isfinite(v) ? std::clamp(v, 0.0, failure_value_cap) : failure_value_cap; }

double integer_power(double x, int k) {
  double r = 1.0;
  for (int i = 0; i < k; ++i) r *= x;
  return r;
}

}  // namespace

ClosedLoopMetrics penalise_failure(const ClosedLoopMetrics& accumulated, const FailureContext& c) {
  ClosedLoopMetrics out = accumulated;
  const double T = c.horizon;
  const double elapsed = std::max(c.t_end, c.Ts);
  for (const ObjectiveInfo& info : objective_catalog()) {
    const double v = clean(accumulated.*(info.member));
    double p = v;
    switch (info.failure) {
      case FailureRule::twice_horizon: p = 2.0 * T; break;
      case FailureRule::fixed_floor: p = std::max(v, info.floor_or_coefficient); break;
      case FailureRule::fall_limit_bound:
        p = std::max(v, info.floor_or_coefficient * integer_power(c.fall_limit, info.fall_limit_power) *
                            integer_power(T, info.horizon_power));
        break;
      case FailureRule::extrapolated: p = std::max(v, 2.0 * v * (T / elapsed)); break;
      case FailureRule::doubled: p = 2.0 * v; break;
      case FailureRule::failure_indicator: p = 1.0; break;
    }
    out.*(info.member) = clean(p);
  }
  return out;
}

void apply_failure_floor(std::span<ObjectiveValues> values, std::span<const bool> failed) {
  if (values.size() != failed.size()) throw std::invalid_argument("apply_failure_floor: sizes differ");
  const auto catalog = objective_catalog();
  const bool any_completed = std::find(failed.begin(), failed.end(), false) != failed.end();
  for (std::size_t k = 0; k < objective_count; ++k) {
    double floor = 0.0;
    if (any_completed) {
      for (std::size_t i = 0; i < values.size(); ++i)
        if (!failed[i]) floor = std::max(floor, values[i][k]);
    } else if (catalog[k].failure == FailureRule::extrapolated || catalog[k].failure == FailureRule::doubled) {
      floor = failure_value_cap;
    }
    for (std::size_t i = 0; i < values.size(); ++i)
      if (failed[i]) values[i][k] = clean(std::max(values[i][k], floor));
  }
}

ClosedLoopMetrics clamp_to_finite(const ClosedLoopMetrics& metrics) {
  ClosedLoopMetrics out = metrics;
  for (const ObjectiveInfo& info : objective_catalog()) out.*(info.member) = clean(metrics.*(info.member));
  return out;
}

}  // namespace smctune
