#include "objectives/trajectory_metrics.hpp"

#include <stdexcept>

namespace smctune {

ClosedLoopMetrics metrics_of_trajectory(std::span<const Sample> trajectory, double Ts, double horizon,
                                        double observer_window_start, const MetricSettings& settings) {
  if (trajectory.empty()) throw std::invalid_argument("metrics_of_trajectory: empty trajectory");
  ClosedLoopMetricsAccumulator accumulator(trajectory.front().x, Ts, horizon, observer_window_start, settings);
  // As in the closed loop, a last sample at the horizon carries a u that is never applied.
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const bool final_sample = i + 1 == trajectory.size() && trajectory[i].t >= horizon - 0.5 * Ts;
    accumulator.add(trajectory[i], !final_sample);
  }
  return accumulator.finish();
}

}  // namespace smctune
