#pragma once
// The finite penalty a failed run (non-finite state or control, fell, singular control)
// receives for every objective, so that no NaN or inf reaches an aggregate or a cost,
// and so that a failed run never scores better than a completed one. Two steps:
//
// 1. penalise_failure (per run, from its own accumulated values): with v the value
//    accumulated until the failure (non-finite v counts as the cap), T the horizon, x_f
//    the fall limit (rad) and t_end the failure time:
//
//   times (settling, rise, reaching)     2 T            (worse than "never" = T)
//   overshoot_x1, final_abs_x1,          max(v, x_f)    (|x1| < x_f while running)
//   steady_state_error_x1
//   ise_x1, iae_x1, itae_x1              max(v, 2 x_f^2 T), max(v, 2 x_f T), max(v, x_f T^2)
//                                        (twice |x1| = x_f held over the whole horizon)
//   ise_x3, iae_x3, itae_x3, effort,     max(v, 2 v T / max(t_end, Ts)): the run's average
//   chattering_* (sums and integrals)    rate extrapolated to the horizon, doubled
//   max_abs_u, observer_rms_error,       2 v
//   overshoot_x3, final_abs_x3, peak_abs_x3, peak_abs_x4, steady_state_error_x3
//   failed                               1
//
// 2. apply_failure_floor (per scenario set, after every run of one evaluation): the
//    values of step 1 depend on the run's own history, and a run that fails at t = 0
//    (e.g. zdot = exact singular at the initial state) has v = 0 for every sum and peak.
//    So every failed run's value of every objective is raised to at least the worst
//    value any completed run of the same set reached (a floor independent of its own
//    value). When no run of the set completed, the sums, integrals and peaks of step 1
//    (extrapolated and doubled rules) are raised to failure_value_cap instead: a set on
//    which every run fails scores the cap on them. Hence, on every objective, a failed
//    run scores no better than any completed run of its set.
//
// Every result is finally clamped to [0, failure_value_cap]. The weighted cost adds
// its own failure term on top (objectives/weighted_cost.hpp), so failing early never pays.
#include <span>

#include "objectives/closed_loop_metrics.hpp"
#include "objectives/objective_catalog.hpp"

namespace smctune {

inline constexpr double failure_value_cap = 1e12;

struct FailureContext {
  double horizon;     // T (s)
  double fall_limit;  // x_f (rad)
  double t_end;       // time the run stopped (s)
  double Ts;          // sample period (s)
};

/// The penalised metrics of a failed run (rules of step 1). Always finite.
ClosedLoopMetrics penalise_failure(const ClosedLoopMetrics& accumulated, const FailureContext& context);

/// Step 2 over one set: values[i] of scenario i (catalogue order, already through step
/// 1 when failed[i]), raised in place. Sizes must agree (std::invalid_argument).
void apply_failure_floor(std::span<ObjectiveValues> values, std::span<const bool> failed);

/// A completed run's metrics with any non-finite or out-of-range value replaced by the
/// cap (defensive: a completed run has finite samples, but u^2 sums may overflow).
ClosedLoopMetrics clamp_to_finite(const ClosedLoopMetrics& metrics);

}  // namespace smctune
