#include "objectives/objective_catalog.hpp"

namespace smctune {
namespace {

using M = ClosedLoopMetrics;
using R = FailureRule;

constexpr Direction lower = Direction::lower_is_better;

// {name, unit, member, failure rule, direction, depends on Ts, rule parameters}
constexpr std::array<ObjectiveInfo, objective_count> kCatalog = {{
    {"settling_time_x1", "s", &M::settling_time_x1, R::twice_horizon, lower, false},
    {"settling_time_x2", "s", &M::settling_time_x2, R::twice_horizon, lower, false},
    {"settling_time_x3", "s", &M::settling_time_x3, R::twice_horizon, lower, false},
    {"settling_time_x4", "s", &M::settling_time_x4, R::twice_horizon, lower, false},
    {"overshoot_x1", "rad", &M::overshoot_x1, R::fall_limit_bound, lower, false, 1.0, 1, 0},
    {"overshoot_x3", "m", &M::overshoot_x3, R::doubled, lower, false},
    {"final_abs_x1", "rad", &M::final_abs_x1, R::fall_limit_bound, lower, false, 1.0, 1, 0},
    {"final_abs_x3", "m", &M::final_abs_x3, R::doubled, lower, false},
    {"peak_abs_x3", "m", &M::peak_abs_x3, R::doubled, lower, false},
    {"peak_abs_x4", "m/s", &M::peak_abs_x4, R::doubled, lower, false},
    {"rise_time_x1", "s", &M::rise_time_x1, R::twice_horizon, lower, false},
    {"ise_x1", "rad^2 s", &M::ise_x1, R::fall_limit_bound, lower, false, 2.0, 2, 1},
    {"iae_x1", "rad s", &M::iae_x1, R::fall_limit_bound, lower, false, 2.0, 1, 1},
    {"itae_x1", "rad s^2", &M::itae_x1, R::fall_limit_bound, lower, false, 1.0, 1, 2},
    {"ise_x3", "m^2 s", &M::ise_x3, R::extrapolated, lower, false},
    {"iae_x3", "m s", &M::iae_x3, R::extrapolated, lower, false},
    {"itae_x3", "m s^2", &M::itae_x3, R::extrapolated, lower, false},
    {"effort", "u^2 s", &M::effort, R::extrapolated, lower, false},
    {"max_abs_u", "u", &M::max_abs_u, R::doubled, lower, false},
    {"chattering_energy", "u^2/s", &M::chattering_energy, R::extrapolated, lower, true},
    {"chattering_tv", "u", &M::chattering_tv, R::extrapolated, lower, true},
    {"chattering_hf_energy", "u^2 s", &M::chattering_hf_energy, R::extrapolated, lower, true},
    {"first_reaching_time_s1", "s", &M::first_reaching_time_s1, R::twice_horizon, lower, false},
    {"first_reaching_time_s2", "s", &M::first_reaching_time_s2, R::twice_horizon, lower, false},
    {"sustained_reaching_time_s1", "s", &M::sustained_reaching_time_s1, R::twice_horizon, lower, false},
    {"sustained_reaching_time_s2", "s", &M::sustained_reaching_time_s2, R::twice_horizon, lower, false},
    {"observer_rms_error", "rad/s^2", &M::observer_rms_error, R::doubled, lower, false},
    {"steady_state_error_x1", "rad", &M::steady_state_error_x1, R::fall_limit_bound, lower, false, 1.0, 1, 0},
    {"steady_state_error_x3", "m", &M::steady_state_error_x3, R::doubled, lower, false},
    {"failed", "1", &M::failed, R::failure_indicator, lower, false},
    {"chattering_energy_applied", "u^2/s", &M::chattering_energy_applied, R::extrapolated, lower, true},
    {"chattering_tv_applied", "u", &M::chattering_tv_applied, R::extrapolated, lower, true},
    {"max_abs_u_applied", "u", &M::max_abs_u_applied, R::doubled, lower, false},
}};

// Every field of ClosedLoopMetrics is listed exactly once.
static_assert(sizeof(ClosedLoopMetrics) == objective_count * sizeof(double));

}  // namespace

std::span<const ObjectiveInfo, objective_count> objective_catalog() { return kCatalog; }

std::string_view to_string(Direction direction) {
  return direction == Direction::lower_is_better ? "lower" : "higher";
}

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
