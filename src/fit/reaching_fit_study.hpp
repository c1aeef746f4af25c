#pragma once
// `smctune fit STUDY` as a library call: for each law of the study, the exact
// reaching-time curve T(s0) on a log grid (quadrature), rk4-simulated points, the Ceres
// fit of its T(s0) model and the analytic bounds; the gain-space surrogate of the PDPRL
// supremum on a seeded admissible sample with the tightness of the corrected (22); and,
// with closed_loop on, the measured reaching time of s1 in the study's closed loop for
// each scenario next to the 1-D prediction from its s1(0).
//
// 1-D prediction: the closed-loop metric is the first time after which |s1| < threshold
// (objectives reached_threshold, 1e-2 by default) holds, so the prediction is the time
// of s' = -R(s) from |s1(0)| down to the threshold, T(|s1(0)|) - T(threshold) (0 when
// |s1(0)| <= threshold). gap = measured - predicted [s]; a run that fails or never
// reaches has measured and gap null.
//
// Outputs carry no NaN: every quantity that may not exist is a std::optional (JSON null).
// Outputs: report/reaching_fit_report.hpp (fit.json, CSVs, figure). Failure behaviour:
// a bad [fit] section is refused when the study is read; numerical failures of a fit
// are reported in its status fields (usable, termination, invalid_evaluations).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fit/fit_settings.hpp"
#include "fit/fixed_time_bound.hpp"
#include "fit/gain_surrogate.hpp"
#include "fit/reaching_time_curve.hpp"
#include "fit/reaching_time_model.hpp"
#include "scenario/scenario_set.hpp"
#include "sim/simulation.hpp"

namespace smctune {

struct LawFit {
  LawKind law = LawKind::pdprl;
  ReachingTimeCurve curve;                        // exact T on the grid, supremum
  std::vector<double> simulated_s0, simulated;    // rk4 points
  std::vector<double> simulated_exact;            // quadrature at simulated_s0 (all > 0)
  ReachingTimeModelFit model;
  std::vector<std::optional<double>> model_curve; // the fitted model on the grid
  std::optional<FixedTimeBound> pdprl_bound;      // Section 2.1.2 terms (PDPRL only)
  std::vector<double> staged_bound_curve;         // (15)+(17)+(19) on the grid (PDPRL only)
  std::optional<double> bound;                    // analytic fixed-time bound [s]: corrected (22)
                                                  // (PDPRL), 1/(k1(r-1)) + 1/(k2(1-r1)) (DPRL)
  std::optional<double> printed_bound;            // (22) as printed (PDPRL only)
};

struct SurrogateReport {
  std::uint64_t seed = 0;
  GainSamplingRanges ranges;
  std::size_t invalid_samples = 0;
  BoundTightness tightness;                       // corrected (22) / exact T_inf on the held-out sample
  std::vector<SurrogateModel> models;             // printed_22, outer_exact
};

struct ClosedLoopReach {
  LawKind law = LawKind::pdprl;
  std::size_t scenario = 0;
  SimulationStatus status = SimulationStatus::completed;
  std::optional<double> s1_initial;               // s1(0); null if the run has no sample
  std::optional<double> measured;                 // closed-loop reaching time [s]
  double predicted = 0.0;                         // 1-D prediction [s]
  std::optional<double> gap;                      // measured - predicted [s]
};

struct ClosedLoopReport {
  std::string scenario_set;
  double threshold = 1e-2;
  std::vector<ClosedLoopReach> runs;
  std::optional<std::size_t> largest_gap;         // index into runs of the largest |gap|
};

struct ReachingFitReport {
  std::string study;
  std::uint64_t seed = 0;
  FitSettings settings;
  std::vector<LawFit> laws;
  SurrogateReport surrogate;
  std::optional<ClosedLoopReport> closed_loop;
};

/// What a fit runs on (study/ builds it: reaching_fit_inputs(study)).
struct ReachingFitInputs {
  std::string study;
  std::uint64_t seed = 1;
  FitSettings settings;
  std::vector<LawKind> laws;
  ClosedLoopSpec closed_loop;   // the study's closed loop (its gains); law set per law
  ScenarioSet scenarios;        // settings.scenario_set, resolved (closed_loop on)
};

/// Runs everything above (the [fit] settings, the laws and gains).
ReachingFitReport run_reaching_fit(const ReachingFitInputs& inputs);

}  // namespace smctune
