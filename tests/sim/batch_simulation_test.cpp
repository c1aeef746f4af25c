// The batch backend (sim/batch_simulation.hpp, docs/batch-backend.md), at every width
// this CPU runs:
//  - agrees with the scalar path on every objective of the robust scenario set (status
//    exactly, values within the documented tolerance);
//  - is deterministic: byte-identical at any thread count, and a lane's result does not
//    depend on the other lanes of its batch or on its position;
//  - lanes that stop early (fell, non-finite at t = 0 and later, singular) get the scalar
//    path's status, instant and penalty, and leave the other lanes' results unchanged.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "evaluate/evaluator.hpp"
#include "objectives/failure_penalty.hpp"
#include "objectives/objective_catalog.hpp"
#include "report/evaluation_report.hpp"
#include "scenario/scenario_set.hpp"
#include "sim/batch_simulation.hpp"
#include "sim/paper_scenario.hpp"
#include "study/study.hpp"
#include "sim/plant_registry.hpp"
#include "support/controller_variants.hpp"

using namespace smctune;

namespace {

Study robust_study(double horizon) {
  Study study = load_study(std::string(SMCTUNE_SOURCE_DIR) + "/studies/robust-pendulum.toml");
  apply_override(study, "horizon=" + std::to_string(horizon));
  return study;
}

Evaluator make_evaluator(const Study& study, BackendOptions backend) {
  EvaluationInputs inputs = evaluation_inputs(study);
  inputs.backend = backend;
  return Evaluator(inputs);
}

std::string fingerprint(const Evaluator& evaluator, const std::vector<Evaluation>& evaluations) {
  std::string s = metrics_csv(evaluations);
  for (const Evaluation& e : evaluations) s += evaluation_to_json(e, evaluator.cost(), evaluator.scenario_set()).dump();
  return s;
}

// The documented tolerance (docs/batch-backend.md), relative to max(|scalar|, 1): 5e-2 for
// the chattering measures, the observer error and the steady-state errors (sums over a
// chattering control, where rounding differences grow), 1e-4 for every other objective;
// a time metric (settling, rise, reaching) may also move by one sample period Ts when the
// state crosses its band within rounding of a sample instant.
bool is_time_metric(const ObjectiveInfo& info) {
  const std::string name(info.name);
  return name.starts_with("settling_time") || name.starts_with("rise_time") || name.starts_with("first_reaching_time") ||
         name.starts_with("sustained_reaching_time");
}

double relative_tolerance(const ObjectiveInfo& info) {
  const std::string name(info.name);
  const bool chattering = name.starts_with("chattering") || name == "observer_rms_error" ||
                          name.starts_with("steady_state_error");
  return chattering ? 5e-2 : 1e-4;
}

bool agree(double batch, double scalar, const ObjectiveInfo& info, double Ts) {
  const double diff = std::abs(batch - scalar);
  if (diff <= relative_tolerance(info) * std::max(std::abs(scalar), 1.0)) return true;
  return is_time_metric(info) && diff <= Ts * (1.0 + 1e-9);
}

bool same_bits(const ClosedLoopMetrics& a, const ClosedLoopMetrics& b) {
  bool same = true;
  ClosedLoopMetrics copy = a;
  ClosedLoopMetrics::for_each_field(copy, b, [&](double& x, const double& y) {
    same = same && std::memcmp(&x, &y, sizeof(double)) == 0;
  });
  return same;
}

bool same_bits(const SimulationResult& a, const SimulationResult& b) {
  return a.status == b.status && std::memcmp(&a.t_end, &b.t_end, sizeof(double)) == 0 && a.steps == b.steps &&
         std::memcmp(a.final_state.data(), b.final_state.data(), sizeof(a.final_state)) == 0 &&
         same_bits(a.metrics, b.metrics);
}

struct LaneCase {
  PlantParams plant;
  PlantState<double> x0{};
  Disturbance disturbance;
};

std::vector<SimulationResult> run_batch(int width, const std::vector<const LaneCase*>& lanes,
                                        const ControllerSpec& controller, const PlantParams& model,
                                        const SimulationOptions& options) {
  std::vector<BatchLane> specs;
  for (const LaneCase* l : lanes) specs.push_back({l->plant, l->x0, &l->disturbance});
  const ScenarioBatch batch(width, specs);
  std::vector<SimulationResult> out(lanes.size());
  simulate_batch(batch, controller, model, options, out);
  return out;
}

SimulationResult run_scalar(const LaneCase& l, const ControllerSpec& controller, const PlantParams& model,
                            const SimulationOptions& options) {
  ClosedLoopSpec spec;
  spec.plant = l.plant;
  spec.model = model;
  spec.controller = controller;
  spec.x0 = l.x0;
  spec.disturbance = l.disturbance;
  spec.options = options;
  return simulate(spec);
}

// A mix of the robust set's kinds of scenario: angles, no / sine / step / noise
// disturbance, perturbed m1 and L (16 lanes).
std::vector<LaneCase> mixed_cases(const ScenarioSet& set) {
  std::vector<LaneCase> cases;
  for (std::size_t i = 0; i < set.scenarios.size() && cases.size() < 16; i += 4) {
    const Scenario& s = set.scenarios[i + (i / 4) % 4];
    cases.push_back({s.plant, s.x0, Disturbance(s.disturbance)});
  }
  return cases;
}

}  // namespace

TEST_CASE("the batch backend is available on x86-64 and reports its widths", "[batch]") {
  const std::vector<int> widths = available_batch_widths();
#if defined(__x86_64__)
  REQUIRE_FALSE(widths.empty());  // SSE2 at least
  CHECK(std::find(widths.begin(), widths.end(), 2) != widths.end());
#endif
  for (int w : widths) CHECK(batch_width_available(w));
  CHECK_FALSE(batch_width_available(3));
  CHECK_FALSE(batch_width_available(32));
  // Width 16 is two AVX-512 registers per lane type: available exactly where 8 is.
  CHECK(batch_width_available(16) == batch_width_available(8));
  if (!widths.empty()) CHECK(native_batch_width() == widths.front());
}

TEST_CASE("batch and scalar agree on every objective of the robust set, statuses exactly", "[batch][evaluator]") {
  const Study study = robust_study(3.0);
  const Evaluator scalar = make_evaluator(study, {EvaluatorBackend::scalar, 0});
  REQUIRE(scalar.backend() == EvaluatorBackend::scalar);
  const double Ts = scalar.simulation_options().Ts;
  for (int width : available_batch_widths()) {
    const Evaluator batch = make_evaluator(study, {EvaluatorBackend::batch, width});
    REQUIRE(batch.backend() == EvaluatorBackend::batch);
    REQUIRE(batch.batch_width() == width);
    for (LawKind law : study.laws) {
      const Evaluation a = scalar.evaluate(scalar.baseline_controller(), law);
      const Evaluation b = batch.evaluate(batch.baseline_controller(), law);
      REQUIRE(a.scenarios.size() == b.scenarios.size());
      double worst_relative = 0.0;
      for (std::size_t i = 0; i < a.scenarios.size(); ++i) {
        INFO("width " << width << ", law " << to_string(law) << ", scenario " << i);
        CHECK(a.scenarios[i].status == b.scenarios[i].status);
        CHECK(a.scenarios[i].t_end == b.scenarios[i].t_end);
        const auto& catalog = objective_catalog();
        for (std::size_t k = 0; k < catalog.size(); ++k) {
          const double x = b.scenarios[i].values[k], y = a.scenarios[i].values[k];
          INFO(catalog[k].name << ": batch " << x << ", scalar " << y);
          CHECK(agree(x, y, catalog[k], Ts));
          if (!is_time_metric(catalog[k]))
            worst_relative = std::max(worst_relative, std::abs(x - y) / std::max(std::abs(y), 1.0));
        }
      }
      CHECK(a.failures == b.failures);
      CHECK(b.cost == Approx(a.cost).epsilon(1e-4));
      UNSCOPED_INFO("width " << width << " " << to_string(law) << ": worst relative difference " << worst_relative);
    }
  }
}

TEST_CASE("batch evaluations are byte-identical at 1 and 2 threads", "[batch][evaluator]") {
  const Study study = robust_study(1.0);
  const Evaluator evaluator = make_evaluator(study, {EvaluatorBackend::batch, 0});
  if (evaluator.backend() != EvaluatorBackend::batch) WARN("no batch width on this CPU: the scalar path is compared instead");
  std::vector<std::string> prints;
  for (int threads : {1, 2}) {
    tbb::global_control control(tbb::global_control::max_allowed_parallelism, threads);
    const std::vector<Evaluation> e = {evaluator.evaluate(evaluator.baseline_controller(), LawKind::pdprl),
                                       evaluator.evaluate(evaluator.baseline_controller(), LawKind::dprl)};
    prints.push_back(fingerprint(evaluator, e));
  }
  CHECK(prints[0] == prints[1]);
}

TEST_CASE("a lane's result does not depend on its batch companions or its position", "[batch]") {
  const Study study = robust_study(1.0);
  const ScenarioSet set = resolve_scenario_set(study);
  const std::vector<LaneCase> cases = mixed_cases(set);
  REQUIRE(cases.size() == 16);
  SimulationOptions options = study.simulation;
  options.horizon = 1.0;
  ControllerSpec controller = study.controller;
  for (int width : available_batch_widths()) {
    INFO("width " << width);
    // Reference: each scenario alone in its batch (the other lanes are padding).
    std::vector<SimulationResult> alone;
    for (const LaneCase& c : cases) alone.push_back(run_batch(width, {&c}, controller, study.plant, options).front());
    // Full batches in index order, in reverse order, and in a stride permutation.
    std::vector<std::vector<std::size_t>> orders(3);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      orders[0].push_back(i);
      orders[1].push_back(cases.size() - 1 - i);
      orders[2].push_back((i * 5) % cases.size());
    }
    for (const auto& order : orders) {
      for (std::size_t start = 0; start < order.size(); start += static_cast<std::size_t>(width)) {
        std::vector<const LaneCase*> lanes;
        for (std::size_t j = start; j < std::min(order.size(), start + static_cast<std::size_t>(width)); ++j) lanes.push_back(&cases[order[j]]);
        const std::vector<SimulationResult> r = run_batch(width, lanes, controller, study.plant, options);
        for (std::size_t j = 0; j < r.size(); ++j) {
          INFO("scenario " << order[start + j]);
          CHECK(same_bits(r[j], alone[order[start + j]]));
        }
      }
    }
  }
}

TEST_CASE("lanes that stop early get the scalar status, instant and penalty, the others are unchanged",
          "[batch][failure]") {
  const ClosedLoopSpec paper = paper_disturbed_scenario(1e-3);
  SimulationOptions options = paper.options;
  options.horizon = 1.5;
  const ControllerSpec controller = paper.controller;
  const PlantParams model = paper.plant;
  const double inf = std::numeric_limits<double>::infinity();

  std::vector<LaneCase> cases;
  cases.push_back({paper.plant, paper.x0, paper.disturbance});                        // 0 completes
  cases.push_back({paper.plant, {0.4, 0.0, 0.1, 0.0}, Disturbance()});                // 1 completes
  cases.push_back({paper.plant, {1.5, 60.0, 0.0, 0.0}, paper.disturbance});          // 2 falls (60 rad/s past 1.5 rad)
  cases.push_back({paper.plant, {0.2, 1e200, 0.0, 0.0}, Disturbance()});             // 3 non-finite at t = 0
  DisturbanceTerm blast;
  blast.kind = DisturbanceTerm::Kind::constant;
  blast.value = 1e308;
  cases.push_back({paper.plant, paper.x0, Disturbance({blast})});                     // 4 non-finite state later
  PlantParams heavy = paper.plant;
  plant_parameter(heavy, "m1") *= 1.2;
  cases.push_back({heavy, {-0.3, 0.0, 0.0, 0.0}, paper.disturbance});                // 5 completes (mismatch)

  const std::vector<std::size_t> failing = {2, 3, 4};
  const std::vector<std::size_t> healthy = {0, 1, 5};
  std::vector<SimulationResult> scalar;
  for (const LaneCase& c : cases) scalar.push_back(run_scalar(c, controller, model, options));
  CHECK(scalar[2].status == SimulationStatus::fell);
  CHECK(scalar[3].status == SimulationStatus::non_finite);
  CHECK(scalar[3].t_end == 0.0);
  CHECK(scalar[4].status == SimulationStatus::non_finite);
  CHECK(scalar[4].t_end > 0.0);
  for (std::size_t i : healthy) CHECK(scalar[i].status == SimulationStatus::completed);

  for (int width : available_batch_widths()) {
    INFO("width " << width);
    // The healthy lanes alone, then the same lanes mixed with the failing ones.
    std::vector<const LaneCase*> healthy_lanes, mixed_lanes;
    for (std::size_t i : healthy) healthy_lanes.push_back(&cases[i]);
    for (std::size_t i = 0; i < cases.size(); ++i) mixed_lanes.push_back(&cases[i]);
    if (mixed_lanes.size() > static_cast<std::size_t>(width)) {
      // Narrow widths: a healthy lane next to each failing one.
      for (std::size_t f : failing) {
        const std::vector<SimulationResult> r = run_batch(width, {&cases[0], &cases[f]}, controller, model, options);
        const std::vector<SimulationResult> alone = run_batch(width, {&cases[0]}, controller, model, options);
        CHECK(same_bits(r[0], alone[0]));
        CHECK(r[1].status == scalar[f].status);
        CHECK(r[1].t_end == scalar[f].t_end);
      }
      continue;
    }
    const std::vector<SimulationResult> h = run_batch(width, healthy_lanes, controller, model, options);
    const std::vector<SimulationResult> m = run_batch(width, mixed_lanes, controller, model, options);
    for (std::size_t j = 0; j < healthy.size(); ++j) {
      INFO("healthy scenario " << healthy[j]);
      CHECK(same_bits(m[healthy[j]], h[j]));
      CHECK(m[healthy[j]].status == SimulationStatus::completed);
    }
    for (std::size_t f : failing) {
      INFO("failing scenario " << f);
      CHECK(m[f].status == scalar[f].status);
      CHECK(m[f].t_end == scalar[f].t_end);
      CHECK(m[f].steps == scalar[f].steps);
      const FailureContext context{options.horizon, options.fall_limit, scalar[f].t_end, options.Ts};
      const ObjectiveValues pb = objective_values(penalise_failure(m[f].metrics, context));
      const ObjectiveValues ps = objective_values(penalise_failure(scalar[f].metrics, context));
      for (std::size_t k = 0; k < pb.size(); ++k) {
        INFO(objective_catalog()[k].name << ": batch " << pb[k] << ", scalar " << ps[k]);
        CHECK(std::isfinite(pb[k]));
        CHECK(agree(pb[k], ps[k], objective_catalog()[k], options.Ts));
      }
    }
  }
  (void)inf;
}

TEST_CASE("exact z' mode: a lane whose control is singular stops as singular_control, as the scalar path",
          "[batch][failure]") {
  const ClosedLoopSpec paper = paper_disturbed_scenario(1e-3);
  SimulationOptions options = paper.options;
  options.horizon = 0.5;
  ControllerSpec controller = paper.controller;
  controller.zdot = ZdotMode::exact;
  controller.surfaces.phi_s = 1e-3;  // q = p / phi_s = 600: b1 - c q b2 changes sign in the layer
  std::vector<LaneCase> cases = {{paper.plant, paper.x0, paper.disturbance},
                                 {paper.plant, {0.3, 0.0, 0.5, 0.0}, Disturbance()}};
  for (int width : available_batch_widths()) {
    std::vector<const LaneCase*> lanes = {&cases[0], &cases[1]};
    const std::vector<SimulationResult> r = run_batch(width, lanes, controller, paper.plant, options);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const SimulationResult s = run_scalar(cases[i], controller, paper.plant, options);
      INFO("width " << width << ", lane " << i << ": scalar " << to_string(s.status));
      CHECK(r[i].status == s.status);
      CHECK(r[i].t_end == s.t_end);
    }
    const SimulationResult s0 = run_scalar(cases[0], controller, paper.plant, options);
    CHECK(s0.status == SimulationStatus::singular_control);
  }
}

TEST_CASE("the scalar backend has no width, an unavailable width is refused", "[batch][evaluator]") {
  const Study study = robust_study(0.5);
  const Evaluator scalar = make_evaluator(study, {EvaluatorBackend::scalar, 0});
  CHECK(scalar.batch_width() == 0);
  CHECK_THROWS_AS(make_evaluator(study, {EvaluatorBackend::batch, 3}), std::invalid_argument);
}

// xsimd 8.1's exp, log, sin and cos differ in the last bit between its AVX-512, AVX2 and
// SSE2 kernels for a small fraction of arguments (docs/batch-backend.md "Vector width"),
// so widths are compared like the scalar path: statuses exactly, values to the tolerance.
// A width is deterministic on its own (the tests above) and selectable (--batch-width).
TEST_CASE("every vector width gives the same statuses and agrees to the tolerance", "[batch][width]") {
  const Study study = robust_study(1.0);
  const std::vector<int> widths = available_batch_widths();
  if (widths.size() < 2) {
    // Catch2 2.x has no SKIP: the warning is printed with the results, never a silent pass
    // (this build compiled one width only, as `make sanitize` does, or the CPU runs one).
    WARN("skipped: " << widths.size() << " batch width(s) in this build on this CPU, nothing to compare");
    return;
  }
  const double Ts = study.simulation.Ts;
  std::vector<std::vector<Evaluation>> runs;
  for (int width : widths) {
    const Evaluator evaluator = make_evaluator(study, {EvaluatorBackend::batch, width});
    std::vector<Evaluation> e;
    for (LawKind law : study.laws) e.push_back(evaluator.evaluate(evaluator.baseline_controller(), law));
    runs.push_back(std::move(e));
  }
  const auto& catalog = objective_catalog();
  for (std::size_t w = 1; w < widths.size(); ++w)
    for (std::size_t l = 0; l < study.laws.size(); ++l)
      for (std::size_t i = 0; i < runs[0][l].scenarios.size(); ++i) {
        INFO("width " << widths[w] << " against " << widths[0] << ", law " << l << ", scenario " << i);
        const ScenarioOutcome& a = runs[0][l].scenarios[i];
        const ScenarioOutcome& b = runs[w][l].scenarios[i];
        CHECK(a.status == b.status);
        for (std::size_t k = 0; k < catalog.size(); ++k) {
          INFO(catalog[k].name);
          CHECK(agree(b.values[k], a.values[k], catalog[k], Ts));
        }
      }
}

// Widths 16, 8 and 4 give the same bits (util/vector_math.hpp: the 8-lane kernel's log is
// the AVX2 log on each half, its sin, cos and exp agree with AVX2's; width 16 is the 8-lane
// kernel's operations on two registers, util/lane_pair.hpp), so a result made on an AVX2
// machine regenerates bit for bit on an AVX-512 one: every law on the robust set, on the
// ideal model and on tune-pendulum's reference rig (filtered-difference velocities; the
// PDPRL's and the observer's powers take logs of every sample's surfaces). The robust set's
// 64 scenarios are four full batches at width 16 (a group's rest would run at 8, the
// 8-lane kernel itself: tests/evaluate/evaluate_many_test.cpp's 18-scenario set).
TEST_CASE("widths 16, 8 and 4 give bit-identical evaluations", "[batch][width]") {
  const std::vector<int> widths = available_batch_widths();
  const bool both = std::count(widths.begin(), widths.end(), 8) == 1 && std::count(widths.begin(), widths.end(), 4) == 1;
  if (!both) {
    WARN("skipped: this build or CPU does not run both the 8- and the 4-lane kernel");
    return;
  }
  for (const bool rig : {false, true}) {
    Study study = robust_study(2.0);
    if (rig) {
      for (const char* o : {"x1_counts_per_rev=4096", "x3_resolution=5e-5", "velocity=filtered_difference", "velocity_tau=5e-3"})
        apply_override(study, o);
    }
    INFO((rig ? "reference rig" : "ideal model"));
    std::vector<std::string> prints;
    for (const int width : {16, 8, 4}) {
      if (!batch_width_available(width)) continue;  // 16 where SMCTUNE_BATCH_WIDTHS leaves it out
      const Evaluator evaluator = make_evaluator(study, {EvaluatorBackend::batch, width});
      std::vector<Evaluation> e;
      for (LawKind law : study.laws) e.push_back(evaluator.evaluate(evaluator.baseline_controller(), law));
      prints.push_back(fingerprint(evaluator, e));
    }
    REQUIRE(prints.size() >= 2);
    for (std::size_t w = 1; w < prints.size(); ++w) CHECK(prints[w] == prints[0]);
  }
}

namespace {

// Lanes with one controller each against each controller on every lane: lane l of the
// first is lane l of the second, bit for bit (distinct scenarios, then one scenario on
// every lane: the evaluator's lanes across candidates).
void check_lane_controllers(int width, const std::vector<LaneCase>& cases, const ControllerSpec& base,
                            const PlantParams& model, const SimulationOptions& options) {
  const std::size_t W = static_cast<std::size_t>(width);
  std::vector<ControllerSpec> controllers;
  for (std::size_t l = 0; l < W; ++l) controllers.push_back(test::controller_variant(base, l));
  for (bool one_scenario : {false, true}) {
    std::vector<BatchLane> specs;
    for (std::size_t l = 0; l < W; ++l) {
      const LaneCase& c = cases[one_scenario ? 0 : l % cases.size()];
      specs.push_back({c.plant, c.x0, &c.disturbance, 11 + (one_scenario ? 0 : l)});
    }
    const ScenarioBatch batch(width, specs);
    std::vector<SimulationResult> per_lane(W);
    simulate_batch(batch, controllers, model, options, per_lane);
    // Not a vacuous comparison: the lanes run to the horizon and their controllers show.
    CHECK(std::count_if(per_lane.begin(), per_lane.end(), [](const SimulationResult& r) {
            return r.status == SimulationStatus::completed;
          }) >= 1);
    if (one_scenario)
      for (std::size_t l = 1; l < W; ++l) CHECK_FALSE(same_bits(per_lane[l].metrics, per_lane[0].metrics));
    for (std::size_t l = 0; l < W; ++l) {
      std::vector<SimulationResult> shared(W);
      simulate_batch(batch, controllers[l], model, options, shared);
      INFO("width " << width << (one_scenario ? ", one scenario" : ", distinct scenarios") << ", lane " << l << ": "
                    << to_string(shared[l].status));
      CHECK(same_bits(per_lane[l], shared[l]));
    }
  }
}

}  // namespace

TEST_CASE("lanes with a controller each: lane l is the bits of its controller on every lane", "[batch][lanes]") {
  const Study study = robust_study(0.5);
  const ScenarioSet set = resolve_scenario_set(study);
  const std::vector<LaneCase> cases = mixed_cases(set);
  SimulationOptions options = study.simulation;
  options.horizon = 0.5;
  // Ideal loop: every law, z' mode and observer.
  for (LawKind law : {LawKind::fprl, LawKind::dprl, LawKind::pdprl})
    for (ZdotMode zdot : {ZdotMode::neglect, ZdotMode::exact})
      for (ObserverKind observer : {ObserverKind::standard, ObserverKind::printed, ObserverKind::none}) {
        ControllerSpec base = study.controller;
        base.law = law, base.zdot = zdot, base.observer = observer;
        INFO(to_string(law) << ", " << (zdot == ZdotMode::exact ? "exact" : "neglect") << ", " << to_string(observer));
        for (int width : available_batch_widths()) check_lane_controllers(width, cases, base, study.plant, options);
      }
  // On a rig (encoder steps, noise, a delay): every velocity estimator, both implementations.
  options.rig.measurement.x1.resolution = 2.0 * 3.141592653589793 / 4096.0;
  options.rig.measurement.x1.noise_std = 1e-3;
  options.rig.measurement.delay_samples = 1;
  for (VelocityEstimate v : {VelocityEstimate::difference, VelocityEstimate::filtered_difference, VelocityEstimate::levant})
    for (ControllerImplementation implementation : {ControllerImplementation::continuous, ControllerImplementation::discrete}) {
      ControllerSpec base = study.controller;
      base.velocity.kind = v, base.implementation = implementation;
      INFO("rig, " << to_string(v) << (implementation == ControllerImplementation::discrete ? ", discrete" : ""));
      for (int width : available_batch_widths()) check_lane_controllers(width, cases, base, study.plant, options);
    }
}

TEST_CASE("lanes whose controllers differ in more than their tunable parameters are refused", "[batch][lanes]") {
  const ClosedLoopSpec paper = paper_disturbed_scenario(1e-3);
  SimulationOptions options = paper.options;
  options.horizon = 0.1;
  const LaneCase c{paper.plant, paper.x0, paper.disturbance};
  for (int width : available_batch_widths()) {
    const std::vector<BatchLane> specs(static_cast<std::size_t>(width), BatchLane{c.plant, c.x0, &c.disturbance});
    const ScenarioBatch batch(width, specs);
    std::vector<SimulationResult> out(static_cast<std::size_t>(width));
    std::vector<ControllerSpec> controllers(static_cast<std::size_t>(width), paper.controller);
    simulate_batch(batch, controllers, paper.plant, options, out);  // alike: accepted
    for (int change = 0; change < 6; ++change) {
      std::vector<ControllerSpec> differing = controllers;
      ControllerSpec& last = differing.back();
      if (change == 0) last.law = LawKind::fprl;
      if (change == 1) last.zdot = ZdotMode::exact;
      if (change == 2) last.observer = ObserverKind::printed;
      if (change == 3) last.u_max = 50.0;
      if (change == 4) last.velocity.kind = VelocityEstimate::difference;
      if (change == 5) last.implementation = ControllerImplementation::discrete;
      INFO("width " << width << ", change " << change);
      CHECK_THROWS_AS(simulate_batch(batch, differing, paper.plant, options, out), std::invalid_argument);
    }
    for (std::size_t count : {0, width + 1, width > 2 ? width - 1 : 0}) {  // neither one nor one per lane
      controllers.resize(static_cast<std::size_t>(count), paper.controller);
      CHECK_THROWS_AS(simulate_batch(batch, controllers, paper.plant, options, out), std::invalid_argument);
    }
  }
}
