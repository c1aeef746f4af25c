#include "control/velocity_estimator_keys.hpp"

namespace smctune {
namespace {

double value_of(const VelocityEstimatorSettings& s, std::string_view key) {
  if (key == "velocity_tau") return s.tau;
  if (key == "levant_lambda0") return s.levant_lambda0;
  if (key == "levant_lambda1") return s.levant_lambda1;
  if (key == "levant_L1") return s.levant_L1;
  return s.levant_L3;  // "levant_L3", the only other key velocity_estimator_keys_read gives
}

}  // namespace

std::vector<std::string_view> velocity_estimator_keys_read(VelocityEstimate kind) {
  switch (kind) {
    case VelocityEstimate::filtered_difference: return {"velocity_tau"};
    case VelocityEstimate::levant: return {"levant_lambda0", "levant_lambda1", "levant_L1", "levant_L3"};
    case VelocityEstimate::exact:
    case VelocityEstimate::difference: return {};
  }
  return {};
}

std::vector<std::string_view> changed_velocity_estimator_keys(const VelocityEstimatorSettings& from,
                                                              const VelocityEstimatorSettings& to) {
  if (from.kind != to.kind) return {"velocity"};
  std::vector<std::string_view> changed;
  for (std::string_view key : velocity_estimator_keys_read(to.kind))
    if (value_of(from, key) != value_of(to, key)) changed.push_back(key);
  return changed;
}

}  // namespace smctune
