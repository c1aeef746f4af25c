#include "codegen/software_in_the_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace smctune {

CApiController::CApiController(const CControllerApi& api) : api_(api), state_(api.state_bytes ? api.state_bytes() : 0) {}

double CApiController::command(long n, const PlantState<double>& seen) {
  // SMCTUNE_MEASURED 2: the positions x1, x3 only; 4: the state as the sensors give it.
  const PlantState<double> y =
      api_.measured == 2 ? PlantState<double>{seen[0], seen[2], 0.0, 0.0} : seen;
  if (n == 0) api_.reset(state_.data(), y.data());
  return api_.step(state_.data(), y.data());
}

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

LoopComparison compare(std::size_t id, const SimulationResult& lib, const SimulationResult& ext) {
  LoopComparison c;
  c.scenario = id;
  c.library_status = to_string(lib.status);
  c.external_status = to_string(ext.status);
  const std::size_t n = std::min(lib.trajectory.size(), ext.trajectory.size());
  c.samples = static_cast<long>(n);
  bool same = lib.status == ext.status && lib.trajectory.size() == ext.trajectory.size() && same_bits(lib.t_end, ext.t_end);
  for (std::size_t i = 0; i < n; ++i) {
    const Sample& a = lib.trajectory[i];
    const Sample& b = ext.trajectory[i];
    c.max_abs_du = std::max(c.max_abs_du, std::abs(b.u - a.u));
    same = same && same_bits(a.u, b.u);
    for (int j = 0; j < 4; ++j) same = same && same_bits(a.x[j], b.x[j]);
  }
  for (int j = 0; j < 4; ++j) same = same && same_bits(lib.final_state[j], ext.final_state[j]);
  c.identical = same;
  c.settling_library = lib.metrics.settling_time_x1;
  c.settling_external = ext.metrics.settling_time_x1;
  c.chattering_library = lib.metrics.chattering_energy;
  c.chattering_external = ext.metrics.chattering_energy;
  return c;
}

}  // namespace

bool SoftwareInTheLoop::all_identical() const {
  return samples() > 0 &&
         std::all_of(scenarios.begin(), scenarios.end(), [](const LoopComparison& c) { return c.identical; });
}

long SoftwareInTheLoop::samples() const {
  long n = 0;
  for (const auto& c : scenarios) n += c.samples;
  return n;
}

std::size_t SoftwareInTheLoop::scenarios_without_samples() const {
  return static_cast<std::size_t>(
      std::count_if(scenarios.begin(), scenarios.end(), [](const LoopComparison& c) { return c.samples == 0; }));
}

double SoftwareInTheLoop::max_abs_du() const {
  double m = 0.0;
  for (const auto& c : scenarios) m = std::max(m, c.max_abs_du);
  return m;
}

double SoftwareInTheLoop::max_abs_settling_difference() const {
  double m = 0.0;
  for (const auto& c : scenarios) m = std::max(m, std::abs(c.settling_external - c.settling_library));
  return m;
}

double SoftwareInTheLoop::max_relative_chattering_difference() const {
  double m = 0.0;
  for (const auto& c : scenarios)
    if (c.chattering_library > 0.0)
      m = std::max(m, std::abs(c.chattering_external - c.chattering_library) / c.chattering_library);
  return m;
}

SoftwareInTheLoop run_software_in_the_loop(const ClosedLoopSpec& base, const ScenarioSet& set, double Ts,
                                           const CControllerApi& api) {
  SoftwareInTheLoop out;
  ClosedLoopSpec discrete = base;
  discrete.controller.implementation = ControllerImplementation::discrete;
  discrete.options.record_every = 1;
  for (const Scenario& scenario : set.scenarios) {
    if (scenario.Ts != Ts) {
      ++out.skipped_other_Ts;
      continue;
    }
    const ClosedLoopSpec spec = scenario_closed_loop(discrete, scenario);
    const SimulationResult library = simulate(spec);
    CApiController external(api);
    const SimulationResult with_external = simulate_with_external(spec, &external);
    out.scenarios.push_back(compare(scenario.id, library, with_external));
  }
  return out;
}

}  // namespace smctune
