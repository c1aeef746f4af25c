#include "tune/validation_study.hpp"

#include "sim/plant_registry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "objectives/failure_penalty.hpp"
#include "tune/worst_case_search.hpp"
#include "util/seed_mixing.hpp"
#include "util/angle_units.hpp"

namespace smctune {
namespace {

// u in [0, 1] -> the coordinate's value (integers rounded to the nearest).
double map_unit(const BoxCoordinate& c, double u) {
  if (c.integer) {
    const double v = std::floor(c.lower + u * (c.upper - c.lower + 1.0));
    return std::clamp(v, c.lower, c.upper);
  }
  return c.lower + u * (c.upper - c.lower);
}

struct Mapping {
  std::vector<BoxCoordinate> box;
  std::vector<std::size_t> free;  // indices of coordinates with lower < upper

  BoxPoint point(std::span<const double> u, std::uint64_t stream) const {
    BoxPoint p;
    p.measurement_stream = stream;
    p.values.resize(box.size());
    for (std::size_t i = 0; i < box.size(); ++i) p.values[i] = box[i].lower;
    for (std::size_t j = 0; j < free.size(); ++j) p.values[free[j]] = map_unit(box[free[j]], u[j]);
    return p;
  }
};

double violation(const ResolvedLimit& l, double value) {
  return l.sense == LimitSense::at_most ? (value - l.limit) / l.scale : (l.limit - value) / l.scale;
}

// One gain set: the sample, then every requirement's search.
void validate_one(const ValidationProblem& problem, const Mapping& map, const ControllerSpec& gains,
                  const std::vector<std::vector<double>>& units, const std::vector<std::uint64_t>& streams,
                  std::vector<RequirementValidation>& out, bool tuned) {
  const std::size_t n = units.size();
  std::vector<ObjectiveValues> values(n);
  std::vector<SimulationStatus> status(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k)
      values[k] = box_objectives(box_closed_loop(problem.base, gains, map.point(units[k], streams[k]), problem.settings.step_time), &status[k]);
  });
  for (std::size_t i = 0; i < problem.limits.size(); ++i) {
    const ResolvedLimit& limit = problem.limits[i];
    std::vector<double> g(n);
    std::size_t violated = 0;
    for (std::size_t k = 0; k < n; ++k) {
      g[k] = violation(limit, values[k][limit.objective]);
      violated += g[k] > 0.0 ? 1 : 0;
    }
    const std::size_t start = static_cast<std::size_t>(std::max_element(g.begin(), g.end()) - g.begin());
    const std::uint64_t stream = streams[start];
    const auto objective = [&](std::span<const double> u) {
      return violation(limit, box_objectives(box_closed_loop(problem.base, gains, map.point(u, stream), problem.settings.step_time))[limit.objective]);
    };
    WorstCaseSearchResult found{units[start], g[start], start + 1, 0};
    if (!map.free.empty())
      found = maximise_over_unit_box(objective, map.free.size(), units, g,
                                     static_cast<std::size_t>(problem.settings.max_evaluations));
    WorstCase w;
    w.point = map.point(found.worst, found.found_at <= n ? streams[found.found_at - 1] : stream);
    w.objectives = box_objectives(box_closed_loop(problem.base, gains, w.point, problem.settings.step_time), &w.status);
    w.value = w.objectives[limit.objective];
    w.margin = -violation(limit, w.value);
    w.found_at = found.found_at;
    w.evaluations = n + found.evaluations;
    w.sample_violations = violated;
    w.violation_probability = wilson_interval(violated, n);
    (tuned ? out[i].tuned : out[i].baseline) = w;
  }
}

}  // namespace

std::vector<BoxCoordinate> box_coordinates(const ValidateSettings& s, const PlantParams& nominal) {
  // m1 and L where the plant type has parameters of those names; a plant without one
  // keeps it out of the box (a coordinate of zero width, never varied).
  const RegisteredPlant& plant = registered_plant(nominal.type);
  const auto relative = [&](std::string_view name, double r) -> BoxCoordinate {
    const auto i = plant.parameter_index(name);
    if (!i) return {std::string(name), "-", 0.0, 0.0, false};
    const double v = nominal.values[*i];
    return {std::string(name), std::string(plant.parameters[*i].unit), v * (1.0 - r), v * (1.0 + r), false};
  };
  return {
      {"x1_deg", "deg", s.x1_deg[0], s.x1_deg[1], false},
      relative("m1", s.m1_relative),
      relative("L", s.L_relative),
      {"sine_amplitude", "rad/s^2", s.sine_amplitude[0], s.sine_amplitude[1], false},
      {"sine_omega", "rad/s", s.sine_omega[0], s.sine_omega[1], false},
      {"sine_phase", "rad", s.sine_phase[0], s.sine_phase[1], false},
      {"step_value", "rad/s^2", s.step_value[0], s.step_value[1], false},
      {"delay_samples", "samples", static_cast<double>(s.delay_samples[0]), static_cast<double>(s.delay_samples[1]), true},
  };
}

ClosedLoopSpec box_closed_loop(const ClosedLoopSpec& base, const ControllerSpec& c, const BoxPoint& p, double step_time) {
  ClosedLoopSpec spec = base;
  spec.controller = c;
  spec.model = base.model.value_or(base.plant);  // the controller keeps the nominal model
  const RegisteredPlant& plant = registered_plant(spec.plant.type);
  if (const auto i = plant.parameter_index("m1")) spec.plant.values[*i] = p.values[1];
  if (const auto i = plant.parameter_index("L")) spec.plant.values[*i] = p.values[2];
  spec.x0[0] = radians_from_degrees(p.values[0]);
  DisturbanceTerm sine;
  sine.kind = DisturbanceTerm::Kind::sine;
  sine.amplitude = p.values[3];
  sine.omega = p.values[4];
  sine.phase = p.values[5];
  DisturbanceTerm step;
  step.kind = DisturbanceTerm::Kind::step;
  step.value = p.values[6];
  step.t_step = step_time;
  spec.disturbance = Disturbance({sine, step});
  spec.options.rig.measurement.delay_samples = static_cast<int>(p.values[7]);
  spec.options.measurement_stream = p.measurement_stream;
  spec.options.record_every = 0;
  return spec;
}

ObjectiveValues box_objectives(const ClosedLoopSpec& spec, SimulationStatus* status) {
  const SimulationResult r = simulate(spec);
  if (status) *status = r.status;
  const SimulationOptions& o = spec.options;
  const ClosedLoopMetrics m = r.status != SimulationStatus::completed
                                  ? penalise_failure(r.metrics, FailureContext{o.horizon, o.fall_limit, r.t_end, o.Ts})
                                  : clamp_to_finite(r.metrics);
  return objective_values(m);
}

ValidationResult validate_gains(const ValidationProblem& problem) {
  ValidationResult result;
  result.study = problem.study;
  result.law = problem.law;
  result.settings = problem.settings;
  Mapping map;
  map.box = box_coordinates(problem.settings, problem.base.model.value_or(problem.base.plant));
  for (std::size_t i = 0; i < map.box.size(); ++i)
    if (map.box[i].lower < map.box[i].upper) map.free.push_back(i);
  result.box = map.box;
  result.searched_dimension = map.free.size();
  // The sample: u from (seed, "validate", k), the noise stream from (seed, "validate-noise", k).
  const std::size_t n = static_cast<std::size_t>(problem.settings.samples);
  std::vector<std::vector<double>> units(n, std::vector<double>(map.free.size()));
  std::vector<std::uint64_t> streams(n);
  for (std::size_t k = 0; k < n; ++k) {
    SplitMix64 g{stream_seed(problem.settings.seed, fnv1a64("validate"), k)};
    for (double& u : units[k]) u = g.uniform();
    streams[k] = stream_seed(problem.settings.seed, fnv1a64("validate-noise"), k);
  }
  result.requirements.resize(problem.limits.size());
  for (std::size_t i = 0; i < problem.limits.size(); ++i) {
    result.requirements[i].limit = problem.limits[i];
    result.requirements[i].bounds_every_scenario = problem.limits[i].aggregate.kind == AggregateKind::max;
  }
  validate_one(problem, map, problem.tuned, units, streams, result.requirements, true);
  validate_one(problem, map, problem.baseline, units, streams, result.requirements, false);
  for (const RequirementValidation& r : result.requirements) {
    if (!r.bounds_every_scenario) continue;
    result.tuned_violates = result.tuned_violates || r.tuned.margin < 0.0;
    result.baseline_violates = result.baseline_violates || r.baseline.margin < 0.0;
  }
  return result;
}

}  // namespace smctune
