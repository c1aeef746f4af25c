#include "sim/controller_parameters.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "control/velocity_estimator_keys.hpp"

namespace smctune {
namespace {

constexpr std::array<std::string_view, 24> kNames = {
    "k",       "k1",      "k2",     "eps1",   "eps2", "alpha1", "alpha2", "beta1", "beta2", "r",
    "r1",      "lambda1", "lambda2", "gamma1", "gamma2", "p",    "phi_s",  "obs_a", "obs_b",
    "velocity_tau", "levant_lambda0", "levant_lambda1", "levant_L1", "levant_L3"};

}  // namespace

Validation ControllerSpec::Validate() const {
  return first_violation(gains.Validate(), surfaces.Validate(), observer_gains.Validate(), rule_positive("u_max", u_max),
                         velocity.Validate());
}

std::span<const std::string_view> tunable_controller_parameters() { return kNames; }

bool is_tunable_controller_parameter(std::string_view name) {
  for (auto n : kNames)
    if (n == name) return true;
  return false;
}

double& controller_parameter(ControllerSpec& spec, std::string_view name) {
  ReachingGains& g = spec.gains;
  SurfaceParams& s = spec.surfaces;
  ObserverGains& o = spec.observer_gains;
  if (name == "k") return g.k;
  if (name == "k1") return g.k1;
  if (name == "k2") return g.k2;
  if (name == "eps1") return g.eps1;
  if (name == "eps2") return g.eps2;
  if (name == "alpha1") return g.alpha1;
  if (name == "alpha2") return g.alpha2;
  if (name == "beta1") return g.beta1;
  if (name == "beta2") return g.beta2;
  if (name == "r") return g.r;
  if (name == "r1") return g.r1;
  if (name == "lambda1") return s.lambda1;
  if (name == "lambda2") return s.lambda2;
  if (name == "gamma1") return s.gamma1;
  if (name == "gamma2") return s.gamma2;
  if (name == "p") return s.p;
  if (name == "phi_s") return s.phi_s;
  if (name == "obs_a") return o.obs_a;
  if (name == "obs_b") return o.obs_b;
  VelocityEstimatorSettings& v = spec.velocity;
  if (name == "velocity_tau") return v.tau;
  if (name == "levant_lambda0") return v.levant_lambda0;
  if (name == "levant_lambda1") return v.levant_lambda1;
  if (name == "levant_L1") return v.levant_L1;
  if (name == "levant_L3") return v.levant_L3;
  throw std::invalid_argument("not a tunable controller parameter: " + std::string(name));
}

double controller_parameter(const ControllerSpec& spec, std::string_view name) {
  return controller_parameter(const_cast<ControllerSpec&>(spec), name);
}

std::vector<std::string_view> changed_velocity_estimator_keys(const ControllerSpec& from, const ControllerSpec& to) {
  if (from.velocity.kind != to.velocity.kind) return {"velocity"};
  std::vector<std::string_view> changed;
  for (std::string_view key : velocity_estimator_keys_read(to.velocity.kind))
    if (controller_parameter(from, key) != controller_parameter(to, key)) changed.push_back(key);
  return changed;
}

}  // namespace smctune
