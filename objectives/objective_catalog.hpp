#pragma once
// The catalogue of per-trajectory objectives: one entry per field of ClosedLoopMetrics
// (definitions and units in objectives/closed_loop_metrics.hpp), in a fixed order that
// is also the column order of metrics.csv. Study files name objectives by `name`.
// Each entry carries the rule that forms its penalty when a run fails
// (objectives/failure_penalty.hpp).
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "objectives/closed_loop_metrics.hpp"

namespace smctune {

/// How a failed run's value of an objective is formed (T horizon, x_f fall limit,
/// v the value accumulated until the failure, t_end the time of the failure):
enum class FailureRule {
  twice_horizon,      // 2 T                          (times: settling, rise, reaching)
  fixed_floor,        // max(v, floor)                (floor given in the entry)
  fall_limit_bound,   // max(v, c x_f^k T^m)          (x1 integrals: |x1| < x_f while running)
  extrapolated,       // max(v, 2 v T / t_end)        (sums and integrals of unbounded signals)
  doubled,            // 2 v                          (peaks and RMS values)
  failure_indicator,  // 1                            (the `failed` objective)
};

/// Which way an objective improves. Every per-trajectory objective of the catalogue is
/// lower-is-better (times, errors, efforts, peaks, chattering, the failure indicator);
/// the field is there so that outputs state it and reducers of other quantities
/// (success rate) can say higher-is-better.
enum class Direction { lower_is_better, higher_is_better };

std::string_view to_string(Direction direction);  // "lower" | "higher"

struct ObjectiveInfo {
  std::string_view name;
  std::string_view unit;
  double ClosedLoopMetrics::*member;
  FailureRule failure;
  Direction direction = Direction::lower_is_better;
  bool depends_on_Ts = false;  // chattering figures: state the Ts they were measured at
  // fixed_floor: floor; fall_limit_bound: coefficient c, powers k of x_f and m of T.
  double floor_or_coefficient = 0.0;
  int fall_limit_power = 0;
  int horizon_power = 0;
};

inline constexpr std::size_t objective_count = 33;
using ObjectiveValues = std::array<double, objective_count>;

/// All objectives, in catalogue order.
std::span<const ObjectiveInfo, objective_count> objective_catalog();

/// Index of the objective called `name`, or nothing.
std::optional<std::size_t> find_objective(std::string_view name);

/// The metrics as an array in catalogue order.
ObjectiveValues objective_values(const ClosedLoopMetrics& metrics);

}  // namespace smctune
