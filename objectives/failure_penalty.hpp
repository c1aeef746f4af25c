#pragma once
// The finite penalty a failed run (non-finite state or control, fell, singular control)
// receives for every objective, so that no NaN or inf reaches an aggregate or a cost.
// Per objective, with v the value accumulated until the failure (non-finite v counts
// as the cap), T the horizon, x_f the fall limit (rad) and t_end the failure time:
//
//   times (settling, rise, reaching)     2 T            (worse than "never" = T)
//   overshoot_x1, overshoot_x3           max(v, 2)
//   ise_x1, iae_x1, itae_x1              max(v, 2 x_f^2 T), max(v, 2 x_f T), max(v, x_f T^2)
//                                        (twice |x1| = x_f held over the whole horizon)
//   steady_state_error_x1                max(v, x_f)
//   ise_x3, iae_x3, itae_x3, effort,     max(v, 2 v T / max(t_end, Ts)): the run's average
//   chattering_* (sums and integrals)    rate extrapolated to the horizon, doubled
//   max_abs_u, observer_rms_error,       2 v
//   steady_state_error_x3
//
// and every result is finally clamped to [0, failure_value_cap]. The weighted cost adds
// its own failure term on top (objectives/weighted_cost.hpp), so failing early never pays.
#include "objectives/closed_loop_metrics.hpp"

namespace smctune {

inline constexpr double failure_value_cap = 1e12;

struct FailureContext {
  double horizon;     // T (s)
  double fall_limit;  // x_f (rad)
  double t_end;       // time the run stopped (s)
  double Ts;          // sample period (s)
};

/// The penalised metrics of a failed run (rules above). Always finite.
ClosedLoopMetrics penalise_failure(const ClosedLoopMetrics& accumulated, const FailureContext& context);

/// A completed run's metrics with any non-finite or out-of-range value replaced by the
/// cap (defensive: a completed run has finite samples, but u^2 sums may overflow).
ClosedLoopMetrics clamp_to_finite(const ClosedLoopMetrics& metrics);

}  // namespace smctune
