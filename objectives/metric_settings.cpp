#include "objectives/metric_settings.hpp"

#include <cmath>
#include <sstream>

namespace smctune {

std::optional<std::string> MetricSettings::problem(double Ts, double horizon) const {
  static constexpr const char* state_names[] = {"x1", "x2", "x3", "x4"};
  for (int i = 0; i < 4; ++i) {
    if (!(bands[i].width > 0.0) || !std::isfinite(bands[i].width))
      return std::string("band_") + state_names[i] + ": band > 0";
    if (!(bands[i].if_zero > 0.0) || !std::isfinite(bands[i].if_zero))
      return std::string("band_") + state_names[i] + ": absolute band for x(0) = 0 > 0";
  }
  if (!(rise_to > 0.0 && rise_to < rise_from && rise_from < 1.0)) return "rise_from, rise_to: 0 < rise_to < rise_from < 1";
  if (!(reached_threshold > 0.0) || !std::isfinite(reached_threshold)) return "reached_threshold: reached_threshold > 0";
  if (!(highpass_cutoff_hz > 0.0 && highpass_cutoff_hz < 0.5 / Ts)) {
    std::ostringstream os;
    os << "highpass_cutoff_hz: 0 < highpass_cutoff_hz < 1 / (2 Ts) = " << 0.5 / Ts << " Hz";
    return os.str();
  }
  if (!(steady_window > 0.0 && steady_window <= horizon)) return "steady_window: 0 < steady_window <= horizon";
  return std::nullopt;
}

}  // namespace smctune
