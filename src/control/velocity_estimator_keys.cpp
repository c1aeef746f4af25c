#include "control/velocity_estimator_keys.hpp"

namespace smctune {

std::vector<std::string_view> velocity_estimator_keys_read(VelocityEstimate kind) {
  switch (kind) {
    case VelocityEstimate::filtered_difference: return {"velocity_tau"};
    case VelocityEstimate::levant: return {"levant_lambda0", "levant_lambda1", "levant_L1", "levant_L3"};
    case VelocityEstimate::exact:
    case VelocityEstimate::difference: return {};
  }
  return {};
}

}  // namespace smctune
