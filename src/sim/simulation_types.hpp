#pragma once
// Options, status and result of one closed-loop simulation (DESIGN.md "One simulation").
#include <cmath>
#include <numbers>
#include <string_view>
#include <vector>

#include "model/affine_plant.hpp"
#include "objectives/closed_loop_metrics.hpp"
#include "objectives/metric_settings.hpp"
#include "objectives/sample.hpp"

namespace smctune {

struct SimulationOptions {
  double Ts = 1e-3;       // controller sample period (s); u is zero-order held over it
  int substeps = 1;       // RK4 steps per sample period (h = Ts / substeps)
  double horizon = 10.0;  // simulated time (s)
  double fall_limit = std::numbers::pi / 2 - 0.01;  // |x1| >= fall_limit ends the run (rad)
  int record_every = 0;   // keep every n-th sample in the trajectory; 0: keep none
  double observer_window_start = -1.0;  // observer RMS from this t (s); < 0: horizon / 2
  MetricSettings metrics;  // bands, windows, cut-off of the objectives (study [objective.metrics])

  long sample_count() const { return std::lround(horizon / Ts); }
  double observer_window() const { return observer_window_start >= 0.0 ? observer_window_start : 0.5 * horizon; }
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
