#pragma once
// `smctune validate` as a library call: after tuning, search for the worst case of every
// requirement instead of sampling it (docs/validate.md).
//
// The box (ValidateSettings): initial angle, true m1 and L about the nominal, a sine
// disturbance (amplitude, frequency, phase) plus a step, the rig's measurement delay; the
// measurement-noise stream is sampled (each Monte Carlo point its own), not searched. A
// point u in [0, 1]^n of the free coordinates (those with lo < hi) maps linearly onto
// the box; the delay rounds to the nearest integer.
//
// Each requirement of the study, resolved on the tuning set against the baseline gains
// (the limit L and scale S of evaluate/requirements.hpp), is applied to one scenario:
//
//   g(theta) = (v(theta) - L) / S  (max),   (L - v(theta)) / S  (min),   margin = -g,
//
// v the objective on that scenario (failure-penalised like an evaluation). For a `max`
// aggregate this is exactly the requirement (it bounds every scenario): a worst case with
// g > 0 violates it. For mean, percentile and CVaR requirements g > 0 in one scenario is
// expected; the probability P(g > 0) over the box is the figure to read.
//
// For the tuned and the baseline gains alike: a Monte Carlo sample of `samples` points
// (probability of violation with its Wilson 95 % interval, tune/proportion_interval.hpp),
// then per requirement the search of tune/worst_case_search.hpp from the sample's worst
// with `max_evaluations` simulations. Deterministic: the sample is drawn from
// settings.seed with SplitMix64, simulated in slots (any thread count, same bits), and
// the search runs one simulation at a time.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "evaluate/requirements.hpp"
#include "objectives/objective_catalog.hpp"
#include "sim/simulation.hpp"
#include "tune/proportion_interval.hpp"
#include "tune/validate_settings.hpp"

namespace smctune {

struct ValidationProblem {
  std::string study;
  ClosedLoopSpec base;            // the study's loop: nominal plant and model, x0, options (rig, metrics)
  LawKind law = LawKind::pdprl;
  ControllerSpec tuned;
  ControllerSpec baseline;
  std::vector<ResolvedLimit> limits;  // the requirements, resolved on the tuning set
  ValidateSettings settings;
};

/// One coordinate of the box.
struct BoxCoordinate {
  std::string name;   // x1_deg, m1, L, sine_amplitude, sine_omega, sine_phase, step_value, delay_samples
  std::string unit;
  double lower = 0.0, upper = 0.0;
  bool integer = false;
};

/// One point of the box, as simulated.
struct BoxPoint {
  std::vector<double> values;          // one per coordinate of box_coordinates() (fixed ones included)
  std::uint64_t measurement_stream = 0;
};

struct WorstCase {
  BoxPoint point;
  ObjectiveValues objectives{};        // every objective at the worst case
  SimulationStatus status = SimulationStatus::completed;
  double value = 0.0;                  // the requirement's objective there
  double margin = 0.0;                 // -g
  std::size_t found_at = 0;            // evaluation (1-based; the sample's first) that found it
  std::size_t evaluations = 0;         // sample + search
  ProportionInterval violation_probability;  // P(g > 0) from the sample
  std::size_t sample_violations = 0;
};

struct RequirementValidation {
  ResolvedLimit limit;
  bool bounds_every_scenario = false;  // a `max` aggregate: the worst case decides
  WorstCase tuned;
  WorstCase baseline;
};

struct ValidationResult {
  std::string study;
  LawKind law = LawKind::pdprl;
  ValidateSettings settings;
  std::vector<BoxCoordinate> box;      // every coordinate (lower == upper: fixed)
  std::size_t searched_dimension = 0;
  std::vector<RequirementValidation> requirements;
  bool tuned_violates = false;         // a worst case of the tuned gains breaks a per-scenario bound
  bool baseline_violates = false;
};

/// The box of `settings` around the nominal plant of `base`.
std::vector<BoxCoordinate> box_coordinates(const ValidateSettings& settings, const PlantParams& nominal);

/// The closed loop of one box point (controller `c`; the step at `step_time`, s).
ClosedLoopSpec box_closed_loop(const ClosedLoopSpec& base, const ControllerSpec& c, const BoxPoint& point,
                               double step_time);

/// Every objective of one simulation at a box point, failure-penalised like an evaluation.
ObjectiveValues box_objectives(const ClosedLoopSpec& spec, SimulationStatus* status = nullptr);

ValidationResult validate_gains(const ValidationProblem& problem);

}  // namespace smctune
