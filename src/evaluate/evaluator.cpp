#include "evaluate/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include "control/decoupled_terminal_smc.hpp"
#include "objectives/failure_penalty.hpp"
#include "sim/closed_loop.hpp"
#include "util/study_error.hpp"

namespace smctune {

struct Evaluator::Impl {
  ScenarioSet set;
  std::vector<Disturbance> disturbances;     // one per scenario, built once (no allocation later)
  std::vector<SimulationOptions> options;    // one per scenario (its Ts)
  PlantParams nominal;                       // the study's plant: what the controller assumes
  SimulationOptions shared_options;
  ControllerSpec baseline;
  ObjectiveSpec objective;
  std::map<LawKind, std::vector<double>> baseline_aggregates;  // A_j of the study's gains, per law
  std::map<LawKind, Evaluation> baseline_evaluations;          // computed for the scales, kept

  // Runs every scenario with one statically composed controller and observer; slot i
  // receives scenario i. The plant type is fixed by the study; its parameters vary.
  template <class Controller, class Observer>
  void run_all(const Controller& controller, const Observer& observer, std::vector<ScenarioOutcome>& slots) const {
    // One scenario per task (each is ~1-3 ms of work): the finest load balance, since
    // scenarios differ in cost (noise terms, early failures).
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, set.scenarios.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) run_one(controller, observer, i, slots[i]);
        },
        tbb::simple_partitioner());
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
    slot.status = r.status;
    slot.t_end = r.t_end;
    slot.failed = r.status != SimulationStatus::completed;
    const ClosedLoopMetrics m =
        slot.failed ? penalise_failure(r.metrics, FailureContext{o.horizon, o.fall_limit, r.t_end, o.Ts})
                    : clamp_to_finite(r.metrics);
    slot.values = objective_values(m);
  }

  template <class Law>
  void dispatch_modes(const ControllerSpec& c, const Law& law, std::vector<ScenarioOutcome>& slots) const {
    const auto with_controller = [&](const auto& controller) {
      switch (c.observer) {
        case ObserverKind::none: run_all(controller, NoObserver{}, slots); return;
        case ObserverKind::printed: run_all(controller, PrintedSuperTwistingObserver{c.observer_gains}, slots); return;
        case ObserverKind::standard: break;
      }
      run_all(controller, SuperTwistingObserver{c.observer_gains}, slots);
    };
    if (c.zdot == ZdotMode::exact) with_controller(DecoupledTerminalSmc<Law, ZdotMode::exact>{c.surfaces, law, c.u_max});
    else with_controller(DecoupledTerminalSmc<Law, ZdotMode::neglect>{c.surfaces, law, c.u_max});
  }

  std::vector<ScenarioOutcome> run(const ControllerSpec& c, LawKind law) const {
    std::vector<ScenarioOutcome> slots(set.scenarios.size());
    with_reaching_law(law, c.gains, [&](const auto& l) { dispatch_modes(c, l, slots); });
    return slots;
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

Evaluator::Evaluator(const EvaluationInputs& inputs) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.objective = inputs.objective;
  m.set = resolve_scenario_set(inputs.scenarios, inputs.base, inputs.seed, inputs.scenario_set);
  m.nominal = inputs.base.plant;
  m.baseline = inputs.baseline;
  m.shared_options = inputs.simulation;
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
  if (m.needs_baseline()) {
    std::vector<LawKind> laws = inputs.laws;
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

}  // namespace smctune
