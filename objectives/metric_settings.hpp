#pragma once
// Definitions that parametrise the per-trajectory objectives of closed_loop_metrics.hpp
// (bands, thresholds, windows, filter cut-off). Plain data with defaults;
// `problem()` names the first broken rule for the study parser to report. Units SI,
// angles in rad, frequencies in Hz where the name says so.
#include <array>
#include <optional>
#include <string>

namespace smctune {

/// A settling band around 0 for one state: |x_i| <= band.
///   relative: band = fraction |x_i(0)|, or `if_zero` (absolute) when x_i(0) = 0;
///   absolute: band = width.
struct SettlingBand {
  bool relative = false;
  double width = 0.01;    // fraction of |x_i(0)| if relative, else units of x_i
  double if_zero = 1e-3;  // absolute band used by a relative band when x_i(0) = 0
};

struct MetricSettings {
  // Settling bands of x1..x4 (defaults: x1 2 % of |x1(0)|, 1e-3 rad if x1(0) = 0;
  // x2 0.05 rad/s; x3 0.01 m; x4 0.01 m/s).
  std::array<SettlingBand, 4> bands = {SettlingBand{true, 0.02, 1e-3}, SettlingBand{false, 0.05, 0.05},
                                       SettlingBand{false, 0.01, 0.01}, SettlingBand{false, 0.01, 0.01}};
  double rise_from = 0.9;            // rise time from |x1| <= rise_from |x1(0)| ...
  double rise_to = 0.1;              // ... to |x1| <= rise_to |x1(0)|  (0 < to < from < 1)
  double reached_threshold = 1e-2;   // |s| below which s1 / s2 count as reached
  double highpass_cutoff_hz = 20.0;  // chattering_hf_energy cut-off (Hz), < 1 / (2 Ts)
  double steady_window = 1.0;        // steady-state error over [T - window, T] (s); > T: all of [0, T]

  struct Problem {
    std::string key;   // e.g. "highpass_cutoff_hz"
    std::string rule;  // e.g. "0 < highpass_cutoff_hz < 1 / (2 Ts) = 500 Hz"
    std::string got;   // the offending value(s)
  };
  /// The first rule broken, or nothing. Ts is the sample period the settings will be
  /// used with (the cut-off must lie below Nyquist 1 / (2 Ts)), horizon the run's T.
  std::optional<Problem> problem(double Ts, double horizon) const;
};

}  // namespace smctune
