#include "fit/fit_settings.hpp"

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

Validation positive(const char* key, double v) {
  if (std::isfinite(v) && v > 0.0) return std::nullopt;
  return RuleViolation{key, std::string(key) + " > 0", text(v)};
}

Validation open_unit(const char* key, double v) {
  if (std::isfinite(v) && v > 0.0 && v < 1.0) return std::nullopt;
  return RuleViolation{key, "0 < " + std::string(key) + " < 1", text(v)};
}

Validation count(const char* key, std::size_t v, std::size_t min, std::size_t max, const char* rule) {
  if (v >= min && v <= max) return std::nullopt;
  return RuleViolation{key, rule, std::to_string(v)};
}

}  // namespace

Validation FitSettings::Validate() const {
  for (auto broken : {positive("s0_min", s0_min), positive("s0_max", s0_max),
                      count("points", points, 8, 100000, "8 <= points <= 100000"),
                      count("simulated_points", simulated_points, 2, 1000, "2 <= simulated_points <= 1000"),
                      positive("robust_scale", model.robust_scale),
                      count("surrogate_train", surrogate_train, 10, 1000000, "10 <= surrogate_train <= 1e6"),
                      count("surrogate_holdout", surrogate_holdout, 10, 1000000, "10 <= surrogate_holdout <= 1e6"),
                      positive("gain_min", ranges.gain_min), positive("gain_max", ranges.gain_max),
                      open_unit("alpha1_min", ranges.alpha1_min), open_unit("alpha1_max", ranges.alpha1_max),
                      open_unit("beta2_min", ranges.beta2_min), open_unit("beta2_max", ranges.beta2_max),
                      open_unit("split_min", ranges.split_min), open_unit("split_max", ranges.split_max)})
    if (broken) return broken;
  // Cross-key rules.
  if (!(s0_max > s0_min)) return RuleViolation{"s0_max", "s0_max > s0_min", std::to_string(s0_max)};
  if (!(ranges.gain_max >= ranges.gain_min))
    return RuleViolation{"gain_max", "gain_max >= gain_min", std::to_string(ranges.gain_max)};
  if (!(ranges.alpha1_max >= ranges.alpha1_min))
    return RuleViolation{"alpha1_max", "alpha1_max >= alpha1_min", std::to_string(ranges.alpha1_max)};
  if (!(ranges.beta2_max >= ranges.beta2_min))
    return RuleViolation{"beta2_max", "beta2_max >= beta2_min", std::to_string(ranges.beta2_max)};
  if (!(ranges.split_max >= ranges.split_min))
    return RuleViolation{"split_max", "split_max >= split_min", std::to_string(ranges.split_max)};
  return std::nullopt;
}

}  // namespace smctune
