// velocity_estimator_keys_read (control/velocity_estimator_keys.hpp) and
// changed_velocity_estimator_keys (sim/controller_parameters.hpp): a key counts only where
// the estimator reads it (tau: filtered_difference; the four Levant settings: levant), in
// the documented order; kinds that differ give "velocity".
#include <catch2/catch.hpp>

#include <string_view>
#include <vector>

#include "control/velocity_estimator_keys.hpp"
#include "sim/controller_parameters.hpp"

using namespace smctune;
using Keys = std::vector<std::string_view>;

TEST_CASE("an estimator's changed keys are the ones it reads", "[control][estimator]") {
  ControllerSpec a;
  ControllerSpec b = a;
  b.velocity.tau = 2e-2;
  b.velocity.levant_L1 = 80.0;
  b.velocity.levant_lambda0 = 2.0;
  b.gains.k = 7.0;  // not the estimator's
  for (VelocityEstimate kind : {VelocityEstimate::exact, VelocityEstimate::difference}) {
    a.velocity.kind = b.velocity.kind = kind;
    CHECK(changed_velocity_estimator_keys(a, b).empty());
    CHECK(velocity_estimator_keys_read(kind).empty());
  }
  a.velocity.kind = b.velocity.kind = VelocityEstimate::filtered_difference;
  CHECK(changed_velocity_estimator_keys(a, b) == Keys{"velocity_tau"});
  CHECK(velocity_estimator_keys_read(VelocityEstimate::filtered_difference) == Keys{"velocity_tau"});
  a.velocity.kind = b.velocity.kind = VelocityEstimate::levant;
  CHECK(changed_velocity_estimator_keys(a, b) == Keys{"levant_lambda0", "levant_L1"});
  CHECK(velocity_estimator_keys_read(VelocityEstimate::levant) ==
        Keys{"levant_lambda0", "levant_lambda1", "levant_L1", "levant_L3"});
  CHECK(changed_velocity_estimator_keys(a, a).empty());
  b.velocity.kind = VelocityEstimate::filtered_difference;
  CHECK(changed_velocity_estimator_keys(a, b) == Keys{"velocity"});
}
