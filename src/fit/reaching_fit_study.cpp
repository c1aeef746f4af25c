#include "fit/reaching_fit_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenario/scenario_set.hpp"
#include "sim/reaching_time.hpp"
#include "sim/simulation.hpp"

namespace smctune {

namespace {

LawFit fit_one_law(LawKind law, const ReachingGains& gains, const FitSettings& settings) {
  LawFit out;
  out.law = law;
  out.curve = exact_reaching_time_curve(law, gains, log_grid(settings.s0_min, settings.s0_max, settings.points));
  out.simulated_s0 = log_grid(settings.s0_min, settings.s0_max, settings.simulated_points);
  for (double s0 : out.simulated_s0) {
    out.simulated.push_back(reaching_time_simulated(law, gains, s0));
    out.simulated_exact.push_back(reaching_time_quadrature(law, gains, s0));
  }
  out.model = fit_reaching_time_model(model_form_for(law), out.curve.s0, out.curve.exact, {}, settings.model);
  for (double s0 : out.curve.s0) out.model_curve.push_back(out.model(s0));
  if (law == LawKind::pdprl) {
    const PiecewiseDoublePowerLaw pdprl = make_piecewise_double_power_law(gains);
    try {
      out.pdprl_bound = fixed_time_bound(pdprl);
      out.bound = out.pdprl_bound->corrected_22;
      out.printed_bound = out.pdprl_bound->printed_22;
      for (double s0 : out.curve.s0) out.staged_bound_curve.push_back(staged_bound(pdprl, s0));
    } catch (const std::invalid_argument&) {
      // Not fixed-time (beta1 != 2 - beta2): the analysis (16)-(22) does not apply.
    }
  } else if (law == LawKind::dprl) {
    // int_0^1 ds/(k2 s^r1) + int_1^inf ds/(k1 s^r): each piece drops the other term.
    out.bound = 1.0 / (gains.k1 * (gains.r - 1.0)) + 1.0 / (gains.k2 * (1.0 - gains.r1));
  }
  return out;
}

SurrogateReport surrogate_report(const FitSettings& settings, std::uint64_t seed) {
  SurrogateReport r;
  r.seed = seed;
  r.ranges = settings.ranges;
  // Held-out gains come from a different stream of the same seed.
  std::size_t invalid_train = 0, invalid_holdout = 0;
  const auto train = evaluate_gain_samples(sample_admissible_gains(settings.surrogate_train, seed, settings.ranges),
                                           &invalid_train);
  const auto holdout = evaluate_gain_samples(
      sample_admissible_gains(settings.surrogate_holdout, seed ^ 0x9e3779b97f4a7c15ULL, settings.ranges), &invalid_holdout);
  r.invalid_samples = invalid_train + invalid_holdout;
  r.tightness = bound_tightness(holdout);
  if (train.size() >= 3 && !holdout.empty()) {
    for (SurrogateStructure s : {SurrogateStructure::printed_22, SurrogateStructure::outer_exact}) {
      SurrogateModel m = fit_surrogate(train, holdout, s);
      m.invalid_samples = r.invalid_samples;
      r.models.push_back(m);
    }
  }
  return r;
}

ClosedLoopReport closed_loop_report(const ReachingFitInputs& in) {
  ClosedLoopReport report;
  const ScenarioSet& set = in.scenarios;
  report.scenario_set = set.name;
  report.threshold = in.closed_loop.options.metrics.reached_threshold;
  double largest = -1.0;
  for (LawKind law : in.laws) {
    for (const Scenario& scenario : set.scenarios) {
      ClosedLoopSpec base = in.closed_loop;
      base.controller.law = law;
      ClosedLoopSpec spec = scenario_closed_loop(std::move(base), scenario);
      spec.options.record_every = static_cast<int>(std::max(1L, spec.options.sample_count()));  // keeps sample 0
      const SimulationResult result = simulate(spec);
      ClosedLoopReach run;
      run.law = law;
      run.scenario = scenario.id;
      run.status = result.status;
      if (!result.trajectory.empty()) run.s1_initial = result.trajectory.front().s1;
      const double s1_abs = run.s1_initial ? std::abs(*run.s1_initial) : 0.0;
      run.predicted = s1_abs > report.threshold
                          ? reaching_time_quadrature(law, in.closed_loop.controller.gains, s1_abs) -
                                reaching_time_quadrature(law, in.closed_loop.controller.gains, report.threshold)
                          : 0.0;
      const double reached = result.metrics.reaching_time_s1;
      const bool never = reached >= spec.options.horizon - 0.5 * spec.options.Ts;
      if (result.status == SimulationStatus::completed && !never && std::isfinite(reached)) {
        run.measured = reached;
        run.gap = reached - run.predicted;
        if (std::abs(*run.gap) > largest) {
          largest = std::abs(*run.gap);
          report.largest_gap = report.runs.size();
        }
      }
      report.runs.push_back(run);
    }
  }
  return report;
}

}  // namespace

ReachingFitReport run_reaching_fit(const ReachingFitInputs& in) {
  ReachingFitReport report;
  report.study = in.study;
  report.seed = in.seed;
  report.settings = in.settings;
  const ReachingGains& gains = in.closed_loop.controller.gains;
  for (LawKind law : in.laws) report.laws.push_back(fit_one_law(law, gains, report.settings));
  report.surrogate = surrogate_report(report.settings, report.settings.surrogate_seed.value_or(in.seed));
  if (report.settings.closed_loop) report.closed_loop = closed_loop_report(in);
  return report;
}

}  // namespace smctune
