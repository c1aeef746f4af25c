#include "objectives/metric_settings.hpp"

#include <cmath>
#include <sstream>

namespace smctune {
namespace {

std::string text(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

}  // namespace

std::optional<MetricSettings::Problem> MetricSettings::problem(double Ts, double horizon) const {
  static constexpr const char* state_names[] = {"x1", "x2", "x3", "x4"};
  for (int i = 0; i < 4; ++i) {
    const std::string key = std::string("band_") + state_names[i];
    if (!(bands[i].width > 0.0) || !std::isfinite(bands[i].width)) return Problem{key, "finite width > 0", text(bands[i].width)};
    if (!(bands[i].if_zero > 0.0) || !std::isfinite(bands[i].if_zero))
      return Problem{key, "finite if_zero > 0", text(bands[i].if_zero)};
  }
  if (!(rise_to > 0.0 && rise_to < rise_from && rise_from < 1.0))
    return Problem{"rise_to", "0 < rise_to < rise_from < 1", text(rise_to) + ", rise_from = " + text(rise_from)};
  if (!(reached_threshold > 0.0) || !std::isfinite(reached_threshold))
    return Problem{"reached_threshold", "reached_threshold > 0", text(reached_threshold)};
  if (!(highpass_cutoff_hz > 0.0 && highpass_cutoff_hz < 0.5 / Ts))
    return Problem{"highpass_cutoff_hz", "0 < highpass_cutoff_hz < 1 / (2 Ts) = " + text(0.5 / Ts) + " Hz",
                   text(highpass_cutoff_hz) + " (Ts = " + text(Ts) + " s)"};
  if (!(steady_window > 0.0) || !std::isfinite(steady_window))
    return Problem{"steady_window", "finite steady_window > 0", text(steady_window)};
  (void)horizon;  // a window longer than the horizon is the whole run (documented)
  return std::nullopt;
}

}  // namespace smctune
