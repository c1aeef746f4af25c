// The rules of [simulation] (SimulationOptions::Validate, sim/simulation_types.hpp).
#include "sim/simulation_types.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace smctune {

long SimulationOptions::sample_count() const {
  const double samples = horizon / Ts;
  if (!(samples >= 0.0 && samples <= max_rk4_steps))
    throw std::invalid_argument("SimulationOptions: horizon / Ts = " + std::to_string(samples) +
                                " is not a sample count in [0, 1e9]");
  return std::lround(samples);
}

Validation SimulationOptions::Validate() const {
  return first_violation(rule_finite_positive("Ts", Ts),
                         rule_integer_between("substeps", substeps, 1, static_cast<std::int64_t>(max_rk4_steps)),
                         rule_finite_positive("horizon", horizon), rule_between("fall_limit", fall_limit, 0.0, std::numbers::pi / 2),
                         rule_integer_between("trajectory_every", record_every, 0, std::numeric_limits<int>::max()),
                         rule_finite("observer_window_start", observer_window_start), rig.Validate());
}

}  // namespace smctune
