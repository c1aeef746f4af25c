// The failure penalty of objectives/failure_penalty.hpp: finite for every objective
// whatever the accumulated values (NaN, inf, huge), following the documented rules.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "objectives/failure_penalty.hpp"
#include "objectives/objective_catalog.hpp"

using namespace smctune;

TEST_CASE("a failed run gets the documented finite penalty for every objective", "[objectives][failure]") {
  ClosedLoopMetrics m;
  m.settling_time_x1 = 0.3;
  m.overshoot_x1 = 0.1;
  m.ise_x1 = 0.01;
  m.effort = 5.0;
  m.chattering_tv = std::numeric_limits<double>::infinity();
  m.chattering_energy = std::numeric_limits<double>::quiet_NaN();
  m.max_abs_u = 7.0;
  const FailureContext c{10.0, 1.5, 2.5, 1e-3};  // T = 10 s, x_f = 1.5 rad, fell at 2.5 s
  const ClosedLoopMetrics p = penalise_failure(m, c);
  for (double v : objective_values(p)) {
    CHECK(std::isfinite(v));
    CHECK(v >= 0.0);
    CHECK(v <= failure_value_cap);
  }
  CHECK(p.settling_time_x1 == 20.0);  // 2 T
  CHECK(p.reaching_time_s2 == 20.0);
  CHECK(p.overshoot_x1 == 2.0);
  CHECK(p.ise_x1 == Approx(2 * 1.5 * 1.5 * 10.0));
  CHECK(p.itae_x1 == Approx(1.5 * 100.0));
  CHECK(p.effort == Approx(2 * 5.0 * 10.0 / 2.5));  // rate extrapolated to T, doubled
  CHECK(p.max_abs_u == 14.0);
  CHECK(p.chattering_tv == failure_value_cap);
  CHECK(p.chattering_energy == failure_value_cap);
}
