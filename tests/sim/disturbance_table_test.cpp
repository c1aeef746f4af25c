// The batch's tabulated disturbance (sim/disturbance_table.hpp): the table lists every
// instant the closed loop computes d at, in its sample period (so every lookup is a hit),
// and a batch that looks d up gives the bits of one that computes it, at every width,
// on the ideal model and on a rig, with 1, 2 and 3 RK4 substeps.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

#include "control/observer.hpp"
#include "model/cart_pendulum.hpp"
#include "sim/batch_simulation.hpp"
#include "sim/closed_loop.hpp"
#include "sim/disturbance_table.hpp"
#include "sim/paper_scenario.hpp"

using namespace smctune;

namespace {

// A force that changes every sample, so the loop does not settle into repeats.
struct WobblingForce {
  template <class T>
  BasicControlOutput<T> compute(const PlantState<T>& x, const AffineTerms<T>&, const T&) const {
    BasicControlOutput<T> out{};
    out.u = T(-20.0) * x[0] - T(3.0) * x[1];
    out.singular = false;
    return out;
  }
};

// d = 0.2 sin t, recording each (period, instant) the loop computes it at.
struct RecordingDisturbance {
  mutable std::vector<std::pair<long, double>> asked;
  double evaluate(double t) const { return 0.2 * std::sin(t); }
  double evaluate_at(long n, double t) const {
    asked.emplace_back(n, t);
    return evaluate(t);
  }
};

bool same_bits(const SimulationResult& a, const SimulationResult& b) {
  bool same = a.status == b.status && a.steps == b.steps && std::memcmp(&a.t_end, &b.t_end, sizeof(double)) == 0 &&
              std::memcmp(a.final_state.data(), b.final_state.data(), sizeof(a.final_state)) == 0;
  ClosedLoopMetrics copy = a.metrics;
  ClosedLoopMetrics::for_each_field(copy, b.metrics, [&](double& x, const double& y) {
    same = same && std::memcmp(&x, &y, sizeof(double)) == 0;
  });
  return same;
}

SimulationOptions options_with(int substeps, bool rig) {
  SimulationOptions o;
  o.Ts = 1e-3;
  o.substeps = substeps;
  o.horizon = 0.7;
  if (rig) {
    o.rig.measurement.x1.resolution = 2.0 * 3.141592653589793 / 4096.0;
    o.rig.actuation.lag_tau = 2e-3;
  }
  return o;
}

}  // namespace

TEST_CASE("the table lists every instant the loop computes d at, in its period", "[disturbance_table]") {
  const int substeps = GENERATE(1, 2, 3);
  const bool rig = GENERATE(false, true);
  INFO("substeps " << substeps << (rig ? ", rig" : ", ideal"));
  const SimulationOptions o = options_with(substeps, rig);
  const CartPendulum plant;
  const RecordingDisturbance d;
  const PlantState<double> x0{0.3, 0.0, 0.0, 0.0};
  const LaneRunResult<double> r = run_closed_loop<double>(plant, plant, false, WobblingForce{}, NoObserver{}, d, x0, o,
                                                          LaneStreams<double>{0}, [](long, const Sample&) {});
  REQUIRE(r.status == static_cast<double>(SimulationStatus::completed));
  const std::vector<double> instants = disturbance_instants(o);
  const std::size_t per = 3 * static_cast<std::size_t>(substeps);
  REQUIRE(instants.size() == static_cast<std::size_t>(o.sample_count() + 1) * per);
  REQUIRE(d.asked.size() > static_cast<std::size_t>(o.sample_count()));  // at least one instant per period
  for (const auto& [n, t] : d.asked) {
    INFO("period " << n << ", t = " << t);
    REQUIRE(n >= 0);
    REQUIRE(n <= o.sample_count());
    const auto first = instants.begin() + static_cast<long>(static_cast<std::size_t>(n) * per);
    CHECK(std::find(first, first + static_cast<long>(per), t) != first + static_cast<long>(per));
  }
  // The memo serves the repeats (stages 2 and 3 share t_n + h/2): fewer than the table holds.
  CHECK(d.asked.size() < instants.size());
}

TEST_CASE("a batch that looks d up gives the bits of one that computes it", "[disturbance_table][batch]") {
  const std::vector<int> widths = available_batch_widths();
  if (widths.empty()) {
    WARN("skipped: no batch width in this build on this CPU");
    return;
  }
  const int substeps = GENERATE(1, 2, 3);
  const bool rig = GENERATE(false, true);
  INFO("substeps " << substeps << (rig ? ", rig" : ", ideal"));
  const ClosedLoopSpec paper = paper_disturbed_scenario(1e-3);
  SimulationOptions o = options_with(substeps, rig);
  o.horizon = 1.5;
  // Lanes: band-limited noise (8 sines), a sine plus a step, the paper's sine; L perturbed.
  DisturbanceTerm noise;
  noise.kind = DisturbanceTerm::Kind::noise;
  noise.rms = 0.1;
  noise.omega_c = 10.0;
  noise.components = 8;
  DisturbanceTerm step;
  step.kind = DisturbanceTerm::Kind::step;
  step.value = 0.3;
  step.t_step = 0.5;
  std::vector<Disturbance> disturbances;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    noise.seed = seed;
    disturbances.emplace_back(std::vector<DisturbanceTerm>{noise});
  }
  disturbances.emplace_back(std::vector<DisturbanceTerm>{paper.disturbance.terms().front(), step});
  disturbances.push_back(paper.disturbance);
  for (const int width : widths) {
    INFO("width " << width);
    std::vector<BatchLane> lanes;
    for (std::size_t i = 0; i < disturbances.size() && lanes.size() < static_cast<std::size_t>(width); ++i) {
      BatchLane lane{paper.plant, paper.x0, &disturbances[i], 7 + i};
      lane.plant.values[1] *= 0.85 + 0.1 * static_cast<double>(i);  // L
      lane.x0[0] *= 0.5 + 0.1 * static_cast<double>(i);
      lanes.push_back(lane);
    }
    ScenarioBatch tabulated(width, lanes);
    tabulated.disturbance_table = std::make_shared<DisturbanceTableCache>(0);  // a table from the first run
    ScenarioBatch computed(width, lanes);
    computed.disturbance_table = nullptr;  // d computed at every instant
    std::vector<SimulationResult> a(lanes.size()), b(lanes.size()), again(lanes.size());
    simulate_batch(tabulated, paper.controller, paper.plant, o, a);
    simulate_batch(computed, paper.controller, paper.plant, o, b);
    simulate_batch(tabulated, paper.controller, paper.plant, o, again);  // the table built by the first run
    // The first run built the table (a later get returns it without filling).
    CHECK(tabulated.disturbance_table->get(o, width, [](DisturbanceTable&) { FAIL("filled twice"); }) != nullptr);
    for (std::size_t i = 0; i < lanes.size(); ++i) {
      INFO("lane " << i);
      CHECK(a[i].status == SimulationStatus::completed);
      CHECK(same_bits(a[i], b[i]));
      CHECK(same_bits(again[i], b[i]));
    }
    // The loop does read the table: a batch whose table was filled beforehand with d = 0
    // at every instant runs as if undisturbed, unlike the disturbed run (every lane has
    // sines), at every substep count; so a lookup that always missed would fail here.
    ScenarioBatch poisoned(width, lanes);  // the default cache: no table for the first 3 uses
    for (int use = 0; use < DisturbanceTableCache::default_uses_without_table; ++use)
      REQUIRE(poisoned.disturbance_table->get(o, width, [](DisturbanceTable&) { FAIL("filled too early"); }) == nullptr);
    REQUIRE(poisoned.disturbance_table->get(o, width, [&](DisturbanceTable& table) {
      for (std::size_t i = 0; i < table.times.size() * static_cast<std::size_t>(width); ++i) table.values[i] = 0.0;
    }) != nullptr);
    std::vector<SimulationResult> p(lanes.size());
    simulate_batch(poisoned, paper.controller, paper.plant, o, p);
    for (std::size_t i = 0; i < lanes.size(); ++i) {
      INFO("lane " << i);
      CHECK(p[i].metrics.observer_rms_error != b[i].metrics.observer_rms_error);
      CHECK_FALSE(same_bits(p[i], b[i]));
    }
    // Other options than the table's: no table (d computed), still the same bits as computing it.
    SimulationOptions longer = o;
    longer.horizon = 2.0;
    std::vector<SimulationResult> c(lanes.size()), e(lanes.size());
    simulate_batch(tabulated, paper.controller, paper.plant, longer, c);
    simulate_batch(computed, paper.controller, paper.plant, longer, e);
    for (std::size_t i = 0; i < lanes.size(); ++i) CHECK(same_bits(c[i], e[i]));
  }
}

TEST_CASE("a table is for its options and width only", "[disturbance_table]") {
  DisturbanceTableCache cache(0);
  SimulationOptions o;
  o.Ts = 1e-2;
  o.horizon = 0.1;
  int fills = 0;
  const auto fill = [&](DisturbanceTable& table) {
    ++fills;
    for (std::size_t i = 0; i < table.times.size(); ++i)
      for (int lane = 0; lane < table.width; ++lane) table.values[i * 4 + static_cast<std::size_t>(lane)] = table.times[i] + lane;
  };
  const DisturbanceTable* t = cache.get(o, 4, fill);
  REQUIRE(t != nullptr);
  CHECK(fills == 1);
  CHECK(t->samples == 10);
  REQUIRE(t->times.size() == 11 * 3);
  // Period 3: t_3 = 0.03, then 0.03 + 0.005 and 0.03 + 0.01; an instant of another period is not found.
  const double t3 = 3.0 * 1e-2;
  const double* v = t->find(3, t3 + 0.5 * 1e-2);
  REQUIRE(v != nullptr);
  CHECK(v[2] == t3 + 0.5 * 1e-2 + 2.0);
  CHECK(t->find(3, 5.0 * 1e-2) == nullptr);
  CHECK(t->find(11, 0.11) == nullptr);
  CHECK(t->find(-1, 0.0) == nullptr);
  CHECK(cache.get(o, 4, fill) == t);  // built once
  CHECK(fills == 1);
  SimulationOptions other = o;
  other.substeps = 2;
  CHECK(cache.get(other, 4, fill) == nullptr);
  CHECK(cache.get(o, 8, fill) == nullptr);
  CHECK(fills == 1);
}
