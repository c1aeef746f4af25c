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
  CHECK(p.sustained_reaching_time_s2 == 20.0);
  CHECK(p.first_reaching_time_s1 == 20.0);
  CHECK(p.overshoot_x1 == 1.5);  // x_f: |x1| < x_f while running
  CHECK(p.failed == 1.0);
  CHECK(p.ise_x1 == Approx(2 * 1.5 * 1.5 * 10.0));
  CHECK(p.itae_x1 == Approx(1.5 * 100.0));
  CHECK(p.effort == Approx(2 * 5.0 * 10.0 / 2.5));  // rate extrapolated to T, doubled
  CHECK(p.max_abs_u == 14.0);
  CHECK(p.chattering_tv == failure_value_cap);
  CHECK(p.chattering_energy == failure_value_cap);
}

TEST_CASE("the failure floor raises a failed run to the set's worst completed value", "[objectives][failure]") {
  // Scenario 0 failed at t = 0 (nothing accumulated), 1 and 2 completed.
  ClosedLoopMetrics completed_a, completed_b, at_start;
  completed_a.chattering_energy = 50.0;
  completed_a.max_abs_u = 3.0;
  completed_b.chattering_energy = 20.0;
  completed_b.max_abs_u = 9.0;
  const FailureContext c{10.0, 1.5, 0.0, 1e-3};
  std::vector<ObjectiveValues> values = {objective_values(penalise_failure(at_start, c)), objective_values(completed_a),
                                         objective_values(completed_b)};
  const bool failed[] = {true, false, false};
  apply_failure_floor(values, failed);
  for (std::size_t k = 0; k < objective_count; ++k) {
    CHECK(values[0][k] >= values[1][k]);
    CHECK(values[0][k] >= values[2][k]);
  }
  CHECK(values[0][*find_objective("chattering_energy")] == 50.0);
  CHECK(values[0][*find_objective("max_abs_u")] == 9.0);
  CHECK(values[1][*find_objective("max_abs_u")] == 3.0);  // completed runs untouched

  // No completed run: sums and peaks go to the cap.
  std::vector<ObjectiveValues> all_failed = {objective_values(penalise_failure(at_start, c))};
  const bool one[] = {true};
  apply_failure_floor(all_failed, one);
  CHECK(all_failed[0][*find_objective("chattering_tv")] == failure_value_cap);
  CHECK(all_failed[0][*find_objective("settling_time_x1")] == 20.0);
}
