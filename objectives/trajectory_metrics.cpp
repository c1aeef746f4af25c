#include "objectives/trajectory_metrics.hpp"

#include <stdexcept>

namespace smctune {

ClosedLoopMetrics metrics_of_trajectory(std::span<const Sample> trajectory, double Ts, double horizon,
                                        double observer_window_start, const MetricSettings& settings) {
  if (trajectory.empty()) throw std::invalid_argument("metrics_of_trajectory: empty trajectory");
  ClosedLoopMetricsAccumulator accumulator(trajectory.front().x, Ts, horizon, observer_window_start, settings);
  for (const Sample& s : trajectory) accumulator.add(s);
  return accumulator.finish();
}

}  // namespace smctune
