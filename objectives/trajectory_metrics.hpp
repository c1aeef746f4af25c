#pragma once
// The objectives of a recorded trajectory: the same definitions as the streaming
// accumulator (objectives/closed_loop_metrics.hpp), as a pure function, for tests and
// for trajectories produced elsewhere. x(0) is taken from the first sample.
// Throws std::invalid_argument for an empty trajectory.
#include <span>

#include "objectives/closed_loop_metrics.hpp"

namespace smctune {

/// Ts: sample period (s); horizon: T (s); observer_window_start (s).
ClosedLoopMetrics metrics_of_trajectory(std::span<const Sample> trajectory, double Ts, double horizon,
                                        double observer_window_start, const MetricSettings& settings = {});

}  // namespace smctune
