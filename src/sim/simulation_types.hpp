#pragma once
// Options, status and result of one closed-loop simulation (docs/model.md, the closed loop as simulated).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "model/affine_plant.hpp"
#include "objectives/closed_loop_metrics.hpp"
#include "objectives/metric_settings.hpp"
#include "objectives/sample.hpp"
#include "sim/rig_settings.hpp"

namespace smctune {

/// The longest run a study may ask for, in RK4 steps: horizon / Ts * substeps <= 1e9
/// (docs/study-inheritance.md "Bounded runs"). Longer runs are refused when the study is
/// read, before anything runs.
inline constexpr double max_rk4_steps = 1e9;

struct SimulationOptions {
  double Ts = 1e-3;       // controller sample period (s); u is zero-order held over it
  int substeps = 1;       // RK4 steps per sample period (h = Ts / substeps)
  double horizon = 10.0;  // simulated time (s)
  double fall_limit = std::numbers::pi / 2 - 0.01;  // |x1| >= fall_limit ends the run (rad)
  int record_every = 0;   // keep every n-th sample in the trajectory; 0: keep none
  double observer_window_start = -1.0;  // observer RMS from this t (s); < 0: horizon / 2
  MetricSettings metrics;  // bands, windows, cut-off of the objectives (study [objective.metrics])
  RigSettings rig;         // sensors and actuator in the loop (study [rig]); default: the ideal loop
  std::uint64_t measurement_stream = 0;  // the run's measurement-noise stream (a scenario's own)

  /// Samples of one run, round(horizon / Ts). Throws std::invalid_argument when
  /// horizon / Ts is not a count in [0, max_rk4_steps] (non-finite, negative, huge:
  /// settings study validation refuses) instead of converting an unrepresentable double
  /// to an integer.
  /// Out of line (simulation_options.cpp): the batch kernels call it, and an inline body
  /// would give each kernel object its own copies of it and of its std::string error path,
  /// compiled with that kernel's -m flags (docs/batch-backend.md "Vector width").
  long sample_count() const;
  /// RK4 steps of one run, horizon / Ts * substeps (a double: it cannot overflow).
  double rk4_steps() const { return horizon / Ts * static_cast<double>(substeps); }
  double observer_window() const { return observer_window_start >= 0.0 ? observer_window_start : 0.5 * horizon; }

  /// The first broken rule, keyed by the [simulation] names: Ts > 0, 1 <= substeps <= 1e9,
  /// horizon > 0, 0 < fall_limit < pi/2, record_every >= 0 (trajectory_every; 0: none
  /// kept), observer_window_start finite (< 0: horizon / 2), then the rig's (RigSettings).
  /// The run's size (horizon / Ts * substeps <= 1e9) is the study's rule, over scenarios.
  Validation Validate() const;
};

/// Why a run ended (Drake simulator_status / Odeint step result style).
enum class SimulationStatus {
  completed,         // reached the horizon
  non_finite,        // a state, the control or the observer became NaN or inf
  fell,              // |x1| >= fall_limit (the pendulum fell / the rope went slack)
  singular_control,  // exact z' mode: denominator b1 - c q b2 ill-posed
};

std::string_view to_string(SimulationStatus status);

struct SimulationResult {
  SimulationStatus status = SimulationStatus::completed;
  double t_end = 0.0;                  // time of the last sample taken (s)
  PlantState<double> final_state{};    // state at t_end
  ClosedLoopMetrics metrics{};         // over [0, t_end]; "never" values are the horizon
  long steps = 0;                      // RK4 steps taken
  std::vector<Sample> trajectory;      // every record_every-th sample, if asked
};

}  // namespace smctune
