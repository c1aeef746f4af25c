#include "objectives/objective_catalog.hpp"

namespace smctune {
namespace {

using M = ClosedLoopMetrics;
using R = FailureRule;

constexpr std::array<ObjectiveInfo, objective_count> kCatalog = {{
    {"settling_time_x1", "s", &M::settling_time_x1, R::twice_horizon},
    {"settling_time_x2", "s", &M::settling_time_x2, R::twice_horizon},
    {"settling_time_x3", "s", &M::settling_time_x3, R::twice_horizon},
    {"settling_time_x4", "s", &M::settling_time_x4, R::twice_horizon},
    {"overshoot_x1", "1", &M::overshoot_x1, R::fixed_floor, 2.0},
    {"overshoot_x3", "1 (m if x3(0) = 0)", &M::overshoot_x3, R::fixed_floor, 2.0},
    {"rise_time_x1", "s", &M::rise_time_x1, R::twice_horizon},
    {"ise_x1", "rad^2 s", &M::ise_x1, R::fall_limit_bound, 2.0, 2, 1},
    {"iae_x1", "rad s", &M::iae_x1, R::fall_limit_bound, 2.0, 1, 1},
    {"itae_x1", "rad s^2", &M::itae_x1, R::fall_limit_bound, 1.0, 1, 2},
    {"ise_x3", "m^2 s", &M::ise_x3, R::extrapolated},
    {"iae_x3", "m s", &M::iae_x3, R::extrapolated},
    {"itae_x3", "m s^2", &M::itae_x3, R::extrapolated},
    {"effort", "u^2 s", &M::effort, R::extrapolated},
    {"max_abs_u", "u", &M::max_abs_u, R::doubled},
    {"chattering_energy", "u^2/s", &M::chattering_energy, R::extrapolated},
    {"chattering_tv", "u", &M::chattering_tv, R::extrapolated},
    {"chattering_hf_energy", "u^2 s", &M::chattering_hf_energy, R::extrapolated},
    {"reaching_time_s1", "s", &M::reaching_time_s1, R::twice_horizon},
    {"reaching_time_s2", "s", &M::reaching_time_s2, R::twice_horizon},
    {"observer_rms_error", "rad/s^2", &M::observer_rms_error, R::doubled},
    {"steady_state_error_x1", "rad", &M::steady_state_error_x1, R::fall_limit_bound, 1.0, 1, 0},
    {"steady_state_error_x3", "m", &M::steady_state_error_x3, R::doubled},
}};

// Every field of ClosedLoopMetrics is listed exactly once.
static_assert(sizeof(ClosedLoopMetrics) == objective_count * sizeof(double));

}  // namespace

std::span<const ObjectiveInfo, objective_count> objective_catalog() { return kCatalog; }

std::optional<std::size_t> find_objective(std::string_view name) {
  for (std::size_t i = 0; i < kCatalog.size(); ++i)
    if (kCatalog[i].name == name) return i;
  return std::nullopt;
}

ObjectiveValues objective_values(const ClosedLoopMetrics& metrics) {
  ObjectiveValues v{};
  for (std::size_t i = 0; i < kCatalog.size(); ++i) v[i] = metrics.*(kCatalog[i].member);
  return v;
}

}  // namespace smctune
