#include "report/provenance_json.hpp"

#include <cmath>

namespace smctune {

nlohmann::json provenance_json(const Provenance& p) {
  return {{"resumed", p.resumed},
          {"threads", p.threads},
          {"mpi_ranks", p.ranks},
          {"backend", p.backend},
          {"batch_width", p.batch_width},
          {"search_seed", p.search_seed},
          {"scenario_seed", p.scenario_seed},
          {"git_commit", p.git_commit},
          {"git_dirty", p.git_dirty},
          {"smctune", p.smctune},
          {"nlopt", p.nlopt},
          {"tbb", p.tbb},
          {"eigen", p.eigen},
          {"tomlplusplus", p.tomlplusplus},
          {"nlohmann_json", p.nlohmann_json},
          {"glibc", p.glibc},
          {"compiler", p.compiler},
          {"host", p.host}};
}

nlohmann::json rig_json(const RigSettings& rig, const VelocityEstimatorSettings& velocity) {
  if (rig.ideal() && velocity.kind == VelocityEstimate::exact) return "ideal";
  const MeasurementSettings& m = rig.measurement;
  const ActuationSettings& a = rig.actuation;
  nlohmann::json j = {{"x1_resolution", m.x1.resolution},
                      {"x1_noise_std", m.x1.noise_std},
                      {"x1_bias", m.x1.bias},
                      {"x3_resolution", m.x3.resolution},
                      {"x3_noise_std", m.x3.noise_std},
                      {"x3_bias", m.x3.bias},
                      {"delay_samples", m.delay_samples},
                      {"velocity", to_string(velocity.kind)},
                      {"velocity_tau", velocity.tau},
                      {"levant_lambda0", velocity.levant_lambda0},
                      {"levant_lambda1", velocity.levant_lambda1},
                      {"levant_L1", velocity.levant_L1},
                      {"levant_L3", velocity.levant_L3},
                      {"computation_delay", a.computation_delay},
                      {"dead_zone", a.dead_zone},
                      {"lag_tau", a.lag_tau},
                      {"viscous_friction", a.viscous_friction},
                      {"coulomb_friction", a.coulomb_friction},
                      {"static_friction", a.static_friction},
                      {"stick_velocity", a.stick_velocity}};
  j["rate_limit"] = std::isfinite(a.rate_limit) ? nlohmann::json(a.rate_limit) : nlohmann::json(nullptr);
  return j;
}

}  // namespace smctune
