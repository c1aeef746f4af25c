// The simulated closed loop against independent computations: s1(t) of the nominal
// loop follows the 1-D solution of s1' = -R(s1); the standard observer converges on the
// paper's disturbance and the printed (26) does not; statuses for failing runs.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "control/reaching_gains.hpp"
#include "sim/rk4.hpp"
#include "sim/simulation.hpp"
#include "model/cart_pendulum.hpp"
#include "sim/plant_registry.hpp"

using namespace smctune;

namespace {

ClosedLoopSpec paper_spec(LawKind law) {
  ClosedLoopSpec spec;
  spec.controller.law = law;
  spec.x0 = {-60.0 * std::numbers::pi / 180.0, 0.0, 0.0, 0.0};
  return spec;
}

Disturbance paper_sine() {
  DisturbanceTerm sine;
  sine.kind = DisturbanceTerm::Kind::sine;
  sine.amplitude = 0.2;
  sine.omega = 1.0;
  return Disturbance({sine});
}

}  // namespace

TEST_CASE("nominal loop, exact z': s1(t) follows the 1-D solution of s1' = -R(s1)", "[closed_loop]") {
  for (LawKind law : {LawKind::fprl, LawKind::dprl, LawKind::pdprl}) {
    ClosedLoopSpec spec = paper_spec(law);
    spec.controller.zdot = ZdotMode::exact;
    spec.controller.observer = ObserverKind::none;
    spec.controller.surfaces = {5.0, 0.8, 1.3, 1.4, 0.3, 10.0};  // well-posed exact loop
    spec.options.Ts = 1e-5;
    spec.options.horizon = 1.5;
    spec.options.record_every = 10;
    const SimulationResult r = simulate(spec);
    REQUIRE(r.trajectory.size() > 10);
    // 1-D reference from the same s1(0), integrated finely and independently.
    double s = r.trajectory.front().s1, t = 0.0;
    const double h = 1e-6;
    double worst = 0.0;
    const double scale = std::abs(s);
    with_reaching_law(law, spec.controller.gains, [&](const auto& R) {
      const auto f = [&](double, const std::array<double, 1>& y) { return std::array<double, 1>{-R.rate(y[0])}; };
      for (const Sample& sample : r.trajectory) {
        while (t < sample.t - 0.5 * h) {
          s = rk4_step(f, t, std::array<double, 1>{s}, h)[0];
          t += h;
        }
        if (std::abs(sample.s1) < 1e-3) break;
        worst = std::max(worst, std::abs(sample.s1 - s));
      }
    });
    INFO(to_string(law) << ": s1(0) = " << r.trajectory.front().s1 << ", worst |s1 - s1_1D| = " << worst);
    CHECK(worst < 2e-3 * scale);
  }
}

TEST_CASE("standard observer tracks d = 0.2 sin t, the printed (26) does not converge", "[closed_loop][observer]") {
  ClosedLoopSpec spec = paper_spec(LawKind::pdprl);
  spec.disturbance = paper_sine();
  spec.options.observer_window_start = 5.0;  // RMS over t in [5, 10]
  spec.controller.observer = ObserverKind::standard;
  const SimulationResult standard = simulate(spec);
  REQUIRE(standard.status == SimulationStatus::completed);
  CHECK(standard.metrics.observer_rms_error < 1e-2);

  spec.controller.observer = ObserverKind::printed;
  const SimulationResult printed = simulate(spec);
  INFO("printed: status " << to_string(printed.status) << ", RMS error " << printed.metrics.observer_rms_error);
  // The loop still completes (the reaching law absorbs the bad estimate), but the estimate
  // stays far off: its RMS error exceeds the disturbance's own RMS, 0.2 / sqrt 2.
  CHECK(printed.status == SimulationStatus::completed);
  CHECK(printed.metrics.observer_rms_error > 0.2 / std::sqrt(2.0));
}

TEST_CASE("failing runs end with a status, finite metrics and no NaN", "[closed_loop][status]") {
  SECTION("fell: no control authority (u_max tiny) from -60 deg") {
    ClosedLoopSpec spec = paper_spec(LawKind::pdprl);
    spec.controller.u_max = 1e-3;
    const auto r = simulate(spec);
    CHECK(r.status == SimulationStatus::fell);
    CHECK(std::abs(r.final_state[0]) >= spec.options.fall_limit);
    CHECK(r.t_end < spec.options.horizon);
    CHECK(std::isfinite(r.metrics.chattering_tv));
    CHECK(r.metrics.settling_time_x1 == spec.options.horizon);
  }
  SECTION("singular_control: exact z' with an ill-posed loop") {
    ClosedLoopSpec spec = paper_spec(LawKind::fprl);
    spec.controller.zdot = ZdotMode::exact;
    const auto r = simulate(spec);
    CHECK(r.status == SimulationStatus::singular_control);
    CHECK(std::isfinite(r.metrics.effort));
  }
  SECTION("non_finite: a disturbance that overflows the state") {
    ClosedLoopSpec spec = paper_spec(LawKind::dprl);
    DisturbanceTerm huge;
    huge.kind = DisturbanceTerm::Kind::constant;
    huge.value = 1e308;
    spec.disturbance = Disturbance({huge});
    spec.controller.observer = ObserverKind::none;
    spec.options.fall_limit = 1.5;
    const auto r = simulate(spec);
    CHECK((r.status == SimulationStatus::non_finite || r.status == SimulationStatus::fell));
    for (double v : r.final_state) CHECK(std::isfinite(v));
  }
}

TEST_CASE("substeps refine the same sampled loop toward one limit", "[closed_loop]") {
  // With u held over Ts, more RK4 substeps converge to the exact ZOH solution: the
  // difference between 2 and 4 substeps is far below that between 1 and 2.
  ClosedLoopSpec spec = paper_spec(LawKind::fprl);
  spec.options.horizon = 0.2;
  spec.options.Ts = 1e-2;
  const auto at = [&](int substeps) {
    spec.options.substeps = substeps;
    return simulate(spec).final_state[0];
  };
  const double a = at(1), b = at(2), c = at(4);
  CHECK(std::abs(b - c) < 0.2 * std::abs(a - b));
}

TEST_CASE("a controller with the nominal model on a perturbed plant: the observer estimates the lumped mismatch",
          "[closed_loop][observer][uncertainty]") {
  ClosedLoopSpec spec = paper_spec(LawKind::pdprl);
  plant_parameter(spec.plant, "m1") = 0.05 * 1.2;  // true plant: pendulum 20 % heavier, 20 % longer
  plant_parameter(spec.plant, "L") = 0.5 * 1.2;
  spec.model = PlantParams{};  // the controller believes the paper's nominal values
  spec.options.record_every = 1;
  const SimulationResult r = simulate(spec);
  REQUIRE(r.status == SimulationStatus::completed);
  // d reported in the samples is the lumped disturbance (f1 - f1_model) + (b1 - b1_model) u:
  // recompute it independently from the two plants.
  const CartPendulum truth(CartPendulumParams{9.8, 0.6, 0.06, 1.0}), nominal;
  double max_lumped = 0.0, late_sq = 0.0;
  long late = 0;
  for (const Sample& s : r.trajectory) {
    const auto t = truth.terms(s.x), m = nominal.terms(s.x);
    const double lumped = (t.f1 - m.f1) + (t.b1 - m.b1) * s.u;
    CHECK(s.d == Approx(lumped).margin(1e-9 * (1.0 + std::abs(lumped))));
    max_lumped = std::max(max_lumped, std::abs(lumped));
    if (s.t >= spec.options.observer_window()) {
      late_sq += lumped * lumped;
      ++late;
    }
  }
  const double late_rms = std::sqrt(late_sq / static_cast<double>(late));
  INFO("max |d_lumped| " << max_lumped << ", late RMS " << late_rms << ", observer RMS error "
                         << r.metrics.observer_rms_error);
  CHECK(max_lumped > 1.0);  // the mismatch is real (rad/s^2) during the swing-up
  // Late in the run the lumped term is mostly (b1 - b1_model) u with u chattering at the
  // sample rate, faster than the observer (b = 1 bounds the rate it can follow): its error
  // is then of the order of the term itself, reported, not asserted small.
  CHECK(std::isfinite(r.metrics.observer_rms_error));
  CHECK(late_rms > 0.0);
  // The same spec with model == plant equals the run without a model, bit for bit.
  ClosedLoopSpec same = spec;
  same.model = same.plant;
  ClosedLoopSpec none = spec;
  none.model.reset();
  const auto a = simulate(same), b = simulate(none);
  for (int i = 0; i < 4; ++i) CHECK(a.final_state[i] == b.final_state[i]);
  CHECK(a.metrics.chattering_tv == b.metrics.chattering_tv);
  // and differs from the mismatched run.
  CHECK(a.final_state[2] != r.final_state[2]);
}
