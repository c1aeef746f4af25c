#include "evaluate/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include "control/decoupled_terminal_smc.hpp"
#include "evaluate/objective_section.hpp"
#include "objectives/failure_penalty.hpp"
#include "sim/batch_simulation.hpp"
#include "sim/closed_loop.hpp"
#include "study/study.hpp"
#include "study/study_error.hpp"

namespace smctune {

struct Evaluator::Impl {
  ScenarioSet set;
  std::vector<Disturbance> disturbances;     // one per scenario, built once (no allocation later)
  std::vector<SimulationOptions> options;    // one per scenario (its Ts)
  PlantParams nominal;                       // the study's plant: what the controller assumes
  SimulationOptions shared_options;
  ControllerSpec baseline;
  ObjectiveSection objective;
  std::map<LawKind, std::vector<double>> baseline_aggregates;  // A_j of the study's gains, per law
  std::map<LawKind, Evaluation> baseline_evaluations;          // computed for the scales, kept

  // Batch backend (docs/batch-backend.md): scenarios grouped once, at construction, into
  // batches of `width` lanes that share Ts and the plant type; scenarios whose
  // disturbance does not fit a lane run on the scalar path (scalar_only).
  int width = 0;                                    // 0: scalar backend
  std::vector<ScenarioBatch> batches;
  std::vector<std::vector<std::size_t>> batch_members;  // scenario ids of batch b's lanes
  std::vector<std::size_t> scalar_only;

  // One scalar task per scenario, or per batch plus one per scalar_only scenario; slot i
  // receives scenario i either way. One task each (a scenario is ~1-3 ms of work, a batch
  // a few times that): the finest load balance, since runs differ in cost (noise terms,
  // early failures).
  void run_all(const ControllerSpec& c, LawKind law, std::vector<ScenarioOutcome>& slots) const {
    const std::size_t tasks = width > 0 ? batches.size() + scalar_only.size() : set.scenarios.size();
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, tasks, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t k = range.begin(); k != range.end(); ++k) {
            if (width > 0 && k < batches.size()) {
              run_batch(c, law, k, slots);
            } else {
              const std::size_t i = width > 0 ? scalar_only[k - batches.size()] : k;
              with_reaching_law(law, c.gains, [&](const auto& l) {
                with_static_controller(c, l, [&](const auto& controller, const auto& observer) {
                  run_one(controller, observer, i, slots[i]);
                });
              });
            }
          }
        },
        tbb::simple_partitioner());
  }

  void run_batch(const ControllerSpec& c, LawKind law, std::size_t b, std::vector<ScenarioOutcome>& slots) const {
    const std::vector<std::size_t>& members = batch_members[b];
    ControllerSpec spec = c;
    spec.law = law;
    std::array<SimulationResult, 8> results;  // widest batch; no allocation (no trajectory)
    const SimulationOptions& o = options[members.front()];  // shared by the batch (same Ts)
    simulate_batch(batches[b], spec, nominal, o, std::span<SimulationResult>(results.data(), members.size()));
    for (std::size_t lane = 0; lane < members.size(); ++lane) finish_slot(results[lane], o, slots[members[lane]]);
  }

  template <class Controller, class Observer>
  void run_one(const Controller& controller, const Observer& observer, std::size_t i, ScenarioOutcome& slot) const {
    const Scenario& scenario = set.scenarios[i];
    const SimulationOptions& o = options[i];
    const SimulationResult r = std::visit(
        [&](const auto& plant) {
          // The scenario perturbs the true plant; the controller keeps the nominal model,
          // so the mismatch is part of the lumped disturbance the observer must estimate.
          using P = std::decay_t<decltype(plant)>;
          const P model({nominal.g, nominal.L, nominal.m1, nominal.m2});
          return simulate_closed_loop(plant, model, controller, observer, disturbances[i], scenario.x0, o);
        },
        make_plant(scenario.plant));
    finish_slot(r, o, slot);
  }

  static void finish_slot(const SimulationResult& r, const SimulationOptions& o, ScenarioOutcome& slot) {
    slot.status = r.status;
    slot.t_end = r.t_end;
    slot.failed = r.status != SimulationStatus::completed;
    const ClosedLoopMetrics m =
        slot.failed ? penalise_failure(r.metrics, FailureContext{o.horizon, o.fall_limit, r.t_end, o.Ts})
                    : clamp_to_finite(r.metrics);
    slot.values = objective_values(m);
  }

  // Calls f(controller, observer) with the static types the runtime choices select.
  template <class Law, class F>
  static void with_static_controller(const ControllerSpec& c, const Law& law, F&& f) {
    const auto with_controller = [&](const auto& controller) {
      switch (c.observer) {
        case ObserverKind::none: f(controller, NoObserver{}); return;
        case ObserverKind::printed: f(controller, PrintedSuperTwistingObserver{c.observer_gains}); return;
        case ObserverKind::standard: break;
      }
      f(controller, SuperTwistingObserver{c.observer_gains});
    };
    if (c.zdot == ZdotMode::exact) with_controller(DecoupledTerminalSmc<Law, ZdotMode::exact>{c.surfaces, law, c.u_max});
    else with_controller(DecoupledTerminalSmc<Law, ZdotMode::neglect>{c.surfaces, law, c.u_max});
  }

  std::vector<ScenarioOutcome> run(const ControllerSpec& c, LawKind law) const {
    std::vector<ScenarioOutcome> slots(set.scenarios.size());
    run_all(c, law, slots);
    return slots;
  }

  // Groups the scenarios into batches: by (Ts, plant type) in order of first appearance;
  // inside a group by the disturbance's term counts (stable: ties keep id order), so a
  // batch's lanes pay for about the same number of sines; then `width` at a time. A lane's
  // result does not depend on its batch, so this order is only for speed.
  void build_batches(int w) {
    width = w;
    std::vector<std::size_t> order;
    std::vector<std::size_t> group_of(set.scenarios.size());
    std::vector<std::pair<double, PlantKind>> groups;
    for (std::size_t i = 0; i < set.scenarios.size(); ++i) {
      if (!fits_batch_lane(disturbances[i])) {
        scalar_only.push_back(i);
        continue;
      }
      const std::pair<double, PlantKind> key{set.scenarios[i].Ts, set.scenarios[i].plant.kind};
      const auto it = std::find(groups.begin(), groups.end(), key);
      group_of[i] = static_cast<std::size_t>(it - groups.begin());
      if (it == groups.end()) groups.push_back(key);
      order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const auto key = [&](std::size_t i) {
        return std::tuple(group_of[i], disturbances[i].sines().size(), disturbances[i].steps().size());
      };
      return key(a) < key(b);
    });
    std::vector<BatchLane> lanes;
    for (std::size_t start = 0; start < order.size();) {
      std::size_t end = start;
      while (end < order.size() && end - start < static_cast<std::size_t>(w) && group_of[order[end]] == group_of[order[start]])
        ++end;
      lanes.clear();
      std::vector<std::size_t> members(order.begin() + static_cast<std::ptrdiff_t>(start),
                                       order.begin() + static_cast<std::ptrdiff_t>(end));
      for (std::size_t i : members) lanes.push_back({set.scenarios[i].plant, set.scenarios[i].x0, &disturbances[i]});
      batches.emplace_back(w, lanes);
      batch_members.push_back(std::move(members));
      start = end;
    }
  }

  // Reductions in index order, after the parallel part.
  void summarise(Evaluation& e) const {
    const std::size_t n = e.scenarios.size();
    std::vector<double> column(n), scratch;
    scratch.reserve(n);
    e.failures = 0;
    for (const ScenarioOutcome& s : e.scenarios) e.failures += s.failed ? 1 : 0;
    e.success_rate = success_rate(e.failures, n);
    for (std::size_t k = 0; k < objective_count; ++k) {
      for (std::size_t i = 0; i < n; ++i) column[i] = e.scenarios[i].values[k];
      ObjectiveAggregates& a = e.aggregated[k];
      a.mean = mean_of(column);
      a.max = max_of(column);
      a.p90 = percentile_of(column, 90.0, scratch);
      a.cvar90 = cvar_of(column, 0.9, scratch);
    }
    e.term_values.clear();
    for (const CostTerm& t : objective.cost.terms) {
      for (std::size_t i = 0; i < n; ++i) column[i] = e.scenarios[i].values[t.objective];
      e.term_values.push_back(aggregate(column, t.aggregate, scratch));
    }
  }

  bool needs_baseline() const {
    return std::any_of(objective.cost.terms.begin(), objective.cost.terms.end(),
                       [](const CostTerm& t) { return t.scale_is_baseline; });
  }

  std::vector<double> baseline_of(LawKind law) const {
    if (auto it = baseline_aggregates.find(law); it != baseline_aggregates.end()) return it->second;
    Evaluation b;  // not cached (evaluate is const): a law outside the study's list
    b.scenarios = run(baseline, law);
    summarise(b);
    return b.term_values;
  }

  // Scales s_j and the cost J of a summarised evaluation.
  void apply_cost(Evaluation& e) const {
    e.term_scales.clear();
    std::vector<double> base;
    if (needs_baseline()) base = baseline_of(objective.baseline_law.value_or(e.law));
    for (std::size_t j = 0; j < objective.cost.terms.size(); ++j) {
      const CostTerm& t = objective.cost.terms[j];
      double s = t.scale;
      if (t.scale_is_baseline) s = base[j] >= baseline_scale_floor && std::isfinite(base[j]) ? base[j] : 1.0;
      e.term_scales.push_back(s);
    }
    e.cost = weighted_cost(objective.cost, e.term_values, e.term_scales, e.failures, e.scenarios.size());
  }

  Evaluation evaluate(const ControllerSpec& controller, LawKind law) const {
    Evaluation e;
    e.law = law;
    e.scenarios = run(controller, law);
    summarise(e);
    apply_cost(e);
    return e;
  }
};

std::string_view to_string(EvaluatorBackend backend) {
  return backend == EvaluatorBackend::batch ? "batch" : "scalar";
}

Evaluator::Evaluator(const Study& study, std::string_view scenario_set, BackendOptions backend)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.objective = objective_section(study);
  m.set = resolve_scenario_set(study, scenario_set);
  m.nominal = study.plant;
  m.baseline = study.controller;
  m.shared_options = study.simulation;
  m.shared_options.record_every = 0;  // never store trajectories in an evaluation
  m.shared_options.metrics = m.objective.metrics;
  m.disturbances.reserve(m.set.scenarios.size());
  m.options.reserve(m.set.scenarios.size());
  for (const Scenario& s : m.set.scenarios) {
    m.disturbances.emplace_back(s.disturbance);
    SimulationOptions o = m.shared_options;
    o.Ts = s.Ts;
    if (auto broken = o.metrics.problem(o.Ts, o.horizon))
      throw StudyError(m.objective.metrics_at + ": key 'objective.metrics." + broken->key + "': rule " + broken->rule +
                       ", got " + broken->got + " in scenario " + std::to_string(s.id));
    m.options.push_back(o);
  }
  if (backend.backend == EvaluatorBackend::batch) {
    const int w = backend.batch_width > 0 ? backend.batch_width : native_batch_width();
    if (backend.batch_width > 0 && !batch_width_available(w))
      throw std::invalid_argument("batch width " + std::to_string(w) + ": not available on this CPU (available: 8, 4, 2 where supported)");
    if (w > 0) m.build_batches(w);
  }
  if (m.needs_baseline()) {
    std::vector<LawKind> laws = study.laws;
    if (m.objective.baseline_law) laws.insert(laws.begin(), *m.objective.baseline_law);
    for (LawKind law : laws) {
      if (m.baseline_aggregates.contains(law)) continue;
      Evaluation b;
      b.law = law;
      b.scenarios = m.run(m.baseline, law);
      m.summarise(b);
      m.baseline_aggregates[law] = b.term_values;
      m.apply_cost(b);
      m.baseline_evaluations.emplace(law, std::move(b));
    }
  }
}

Evaluator::~Evaluator() = default;
Evaluator::Evaluator(Evaluator&&) noexcept = default;
Evaluator& Evaluator::operator=(Evaluator&&) noexcept = default;

Evaluation Evaluator::evaluate(const ControllerSpec& controller, LawKind law) const {
  return impl_->evaluate(controller, law);
}

Evaluation Evaluator::evaluate_baseline(LawKind law) const {
  if (auto it = impl_->baseline_evaluations.find(law); it != impl_->baseline_evaluations.end()) return it->second;
  return impl_->evaluate(impl_->baseline, law);
}

const ScenarioSet& Evaluator::scenario_set() const { return impl_->set; }
const WeightedCost& Evaluator::cost() const { return impl_->objective.cost; }
const ControllerSpec& Evaluator::baseline_controller() const { return impl_->baseline; }
const SimulationOptions& Evaluator::simulation_options() const { return impl_->shared_options; }
EvaluatorBackend Evaluator::backend() const {
  return impl_->width > 0 ? EvaluatorBackend::batch : EvaluatorBackend::scalar;
}
int Evaluator::batch_width() const { return impl_->width; }

}  // namespace smctune
