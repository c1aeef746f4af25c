#include "objectives/failure_penalty.hpp"

#include <algorithm>
#include <cmath>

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
    }
    out.*(info.member) = clean(p);
  }
  return out;
}

ClosedLoopMetrics clamp_to_finite(const ClosedLoopMetrics& metrics) {
  ClosedLoopMetrics out = metrics;
  for (const ObjectiveInfo& info : objective_catalog()) out.*(info.member) = clean(metrics.*(info.member));
  return out;
}

}  // namespace smctune
