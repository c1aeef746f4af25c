#include "sim/batch_simulation.hpp"

#include "sim/plant_registry.hpp"

#include <stdexcept>
#include <string>

namespace smctune {

namespace {

// GCC's and Clang's cpu-feature test also checks that the OS saves the wide registers
// (XCR0), which xsimd 8.1's own detection does not.
bool cpu_runs(int width) {
#if defined(SMCTUNE_WITHOUT_WIDTH_16) || defined(SMCTUNE_WITHOUT_WIDTH_8)
  if (width == 16) return false;  // not compiled in, or without the 8 lanes its partial batches run at
#endif
#ifdef SMCTUNE_WITHOUT_WIDTH_8
  if (width == 8) return false;  // not compiled in (CMake SMCTUNE_BATCH_WIDTHS)
#endif
#ifdef SMCTUNE_WITHOUT_WIDTH_4
  if (width == 4) return false;
#endif
#ifdef SMCTUNE_WITHOUT_WIDTH_2
  if (width == 2) return false;
#endif
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  switch (width) {
    case 16:  // two AVX-512 registers per lane type
    case 8:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
    case 4: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case 2: return __builtin_cpu_supports("sse2");
    default: return false;
  }
#else
  (void)width;
  return false;
#endif
}

}  // namespace

std::vector<int> available_batch_widths() {
  std::vector<int> widths;
  for (int w : {16, 8, 4, 2})
    if (cpu_runs(w)) widths.push_back(w);
  return widths;
}

int native_batch_width() {
  static const int width = [] {
    const std::vector<int> w = available_batch_widths();
    return w.empty() ? 0 : w.front();
  }();
  return width;
}

bool batch_width_available(int width) { return (width == 16 || width == 8 || width == 4 || width == 2) && cpu_runs(width); }

int resolved_batch_width(int requested) {
  if (requested <= 0) return native_batch_width();
  if (!batch_width_available(requested))
    throw std::invalid_argument("batch width " + std::to_string(requested) +
                                ": not available on this CPU (available: 16, 8, 4, 2 where supported)");
  return requested;
}

bool fits_batch_lane(const Disturbance& d) {
  return d.steps().size() <= max_batch_steps && d.sines().size() <= max_batch_sines;
}

ScenarioBatch::ScenarioBatch(int w, std::span<const BatchLane> lane_specs) : width(w) {
  if (!batch_width_available(w)) throw std::invalid_argument("batch width " + std::to_string(w) + " is not available");
  if (lane_specs.empty() || lane_specs.size() > static_cast<std::size_t>(w))
    throw std::invalid_argument("batch: expected 1 to " + std::to_string(w) + " lanes, got " +
                                std::to_string(lane_specs.size()));
  lanes = static_cast<int>(lane_specs.size());
  type = lane_specs.front().plant.type;
  const std::size_t W = static_cast<std::size_t>(w);
  for (const BatchLane& l : lane_specs) {
    if (l.plant.type != type) throw std::invalid_argument("batch: every lane must have the same plant type");
    if (l.disturbance == nullptr || !fits_batch_lane(*l.disturbance))
      throw std::invalid_argument("batch: a lane's disturbance has too many terms for the batch path");
    step_count = std::max(step_count, l.disturbance->steps().size());
    sine_count = std::max(sine_count, l.disturbance->sines().size());
  }
  const std::size_t n_parameters = registered_plant(type).parameters.size();
  parameters.assign(n_parameters * W, 0.0), constant.assign(W, 0.0);
  for (auto& x : x0) x.assign(W, 0.0);
  measurement_stream.assign(W, 0);
  step_t.assign(step_count * W, 0.0), step_value.assign(step_count * W, 0.0), step_present.assign(step_count * W, 0.0);
  sine_amplitude.assign(sine_count * W, 0.0), sine_omega.assign(sine_count * W, 0.0);
  sine_phase.assign(sine_count * W, 0.0), sine_present.assign(sine_count * W, 0.0);
  for (std::size_t lane = 0; lane < W; ++lane) {
    // Padding lanes repeat lane 0: a valid scenario, so they stop no earlier than it.
    const BatchLane& l = lane_specs[lane < lane_specs.size() ? lane : 0];
    for (std::size_t k = 0; k < n_parameters; ++k) parameters[k * W + lane] = l.plant.values[k];
    for (std::size_t i = 0; i < 4; ++i) x0[i][lane] = l.x0[i];
    measurement_stream[lane] = l.measurement_stream;
    constant[lane] = l.disturbance->constant();
    const auto& steps = l.disturbance->steps();
    for (std::size_t j = 0; j < steps.size(); ++j) {
      step_t[j * W + lane] = steps[j].t_step;
      step_value[j * W + lane] = steps[j].value;
      step_present[j * W + lane] = 1.0;
    }
    const auto& sines = l.disturbance->sines();
    for (std::size_t j = 0; j < sines.size(); ++j) {
      sine_amplitude[j * W + lane] = sines[j].amplitude;
      sine_omega[j * W + lane] = sines[j].omega;
      sine_phase[j * W + lane] = sines[j].phase;
      sine_present[j * W + lane] = 1.0;
    }
  }
}

bool lanes_can_share_batch(const ControllerSpec& a, const ControllerSpec& b) {
  return a.law == b.law && a.zdot == b.zdot && a.observer == b.observer && a.u_max == b.u_max &&
         a.velocity.kind == b.velocity.kind && a.implementation == b.implementation;
}

void simulate_batch(const ScenarioBatch& batch, const ControllerSpec& controller, const PlantParams& model,
                    const SimulationOptions& options, std::span<SimulationResult> out) {
  simulate_batch(batch, std::span<const ControllerSpec>(&controller, 1), model, options, out);
}

void simulate_batch(const ScenarioBatch& batch, std::span<const ControllerSpec> controllers, const PlantParams& model,
                    const SimulationOptions& options, std::span<SimulationResult> out) {
  if (out.size() != static_cast<std::size_t>(batch.lanes))
    throw std::invalid_argument("simulate_batch: expected one result slot per lane");
  if (controllers.size() != 1 && controllers.size() != out.size())
    throw std::invalid_argument("simulate_batch: expected one controller, or one per lane");
  for (const ControllerSpec& c : controllers)
    if (!lanes_can_share_batch(controllers.front(), c))
      throw std::invalid_argument(
          "simulate_batch: the lanes' controllers differ in more than their tunable parameters (law, z' mode, observer, u_max, velocity estimator or implementation)");
  if (options.record_every != 0) throw std::invalid_argument("simulate_batch: trajectories are not recorded in a batch");
  if (model.type != batch.type) throw std::invalid_argument("model: expected the plant's type, got another plant type");
  const RegisteredPlant& plant = registered_plant(batch.type);
  switch (batch.width) {
    case 16: plant.batch[0](batch, controllers, model, options, out); return;
    case 8: plant.batch[1](batch, controllers, model, options, out); return;
    case 4: plant.batch[2](batch, controllers, model, options, out); return;
    case 2: plant.batch[3](batch, controllers, model, options, out); return;
    default: throw std::invalid_argument("simulate_batch: unsupported width " + std::to_string(batch.width));
  }
}

}  // namespace smctune
