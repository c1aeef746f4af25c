#pragma once
// The batch backend (docs/batch-backend.md): W scenarios that share the controller's
// choices and model, Ts, horizon and metric settings are simulated in lock-step, one
// per lane of a SIMD register (W = 8 with AVX-512, 4 with AVX2 + FMA, 2 with SSE2; W = 16
// is two AVX-512 registers, util/lane_pair.hpp, the 8-lane kernel's bits), by the same
// loop as one scenario (sim/closed_loop.hpp run_closed_loop, instantiated with an xsimd
// batch or a pair of them). Per lane: the true plant's parameters, x(0) and
// the disturbance's terms, in structure-of-arrays form (ScenarioBatch), and, when given
// one controller per lane, the controller's tunable parameters ("Lanes across candidates").
//
// The vector width is chosen at run time from the CPU (and the OS's saved register
// state), so one binary runs on any x86-64 and uses AVX-512 where it exists: each width
// is a translation unit compiled with its own -m flags (batch_kernel_*.cpp).
//
// Agreement with the scalar path: xsimd's sin, cos, pow are not bit-identical to libm, so
// a lane's metrics agree with simulate() of the same scenario to a tolerance (stated in
// docs/batch-backend.md), its status and failure instant exactly in the tested sets.
// A lane's result depends only on its own scenario: not on the other lanes, not on the
// batch's composition or order (elementwise maths, absent disturbance terms skipped by
// mask), so evaluations are byte-identical at any thread count and any batching of the
// same width. Stopped lanes (fell, non-finite, singular) are masked, not branched on.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "model/plant_params.hpp"
#include "sim/disturbance.hpp"
#include "sim/disturbance_table.hpp"
#include "sim/simulation.hpp"

namespace smctune {

/// Widths compiled into this binary and runnable on this CPU, widest first (may be empty:
/// the scalar path is then the only one).
std::vector<int> available_batch_widths();
/// The widest available width, or 0 when none is.
int native_batch_width();
/// True when `width` is compiled in and this CPU runs it.
bool batch_width_available(int width);
/// The width a batch run asked for `requested` lanes uses: `requested` itself when it is
/// available, the native width for 0 (0 again when this CPU has none: the scalar path).
/// Throws std::invalid_argument for a requested width this CPU does not run.
int resolved_batch_width(int requested);

/// The most lanes a batch has (width 16: two AVX-512 registers).
inline constexpr std::size_t max_batch_width = 16;
/// Most disturbance terms a batch lane may have (the batch loop keeps them on the stack:
/// it allocates nothing); a scenario with more is simulated by the scalar path.
inline constexpr std::size_t max_batch_steps = 32;
inline constexpr std::size_t max_batch_sines = 256;

/// One scenario of a batch. The disturbance is copied (its resolved terms).
struct BatchLane {
  PlantParams plant;
  PlantState<double> x0{};
  const Disturbance* disturbance = nullptr;
  std::uint64_t measurement_stream = 0;  // the lane's measurement-noise stream (a rig's noise)
};

/// W lanes in structure-of-arrays form, built once (this allocates), simulated any number
/// of times without allocating. Lanes past `lanes` repeat lane 0 (their results are
/// discarded). Arrays are indexed [lane] or [term * width + lane].
struct ScenarioBatch {
  /// 1 <= lanes.size() <= width; every lane the same plant type and at most
  /// max_batch_steps / max_batch_sines terms; width available. Throws
  /// std::invalid_argument otherwise.
  ScenarioBatch(int width, std::span<const BatchLane> lanes);

  int width = 0;
  int lanes = 0;
  std::uint32_t type = 0;         // the lanes' plant type (sim/plant_registry.hpp)
  std::vector<double> parameters;  // [k * width + lane]: parameter k of the type
  std::array<std::vector<double>, 4> x0;
  std::vector<double> constant;
  std::size_t step_count = 0;   // max over the lanes
  std::size_t sine_count = 0;   // max over the lanes (noise expanded into its sines)
  std::vector<double> step_t, step_value, step_present;                   // present: 1 or 0
  std::vector<double> sine_amplitude, sine_omega, sine_phase, sine_present;
  std::vector<std::uint64_t> measurement_stream;  // [lane]
  /// d(t) of every lane at the loop's instants, built at the fourth evaluation of a batch
  /// with sines and shared by every copy of this batch (sim/disturbance_table.hpp).
  std::shared_ptr<const DisturbanceTableCache> disturbance_table = std::make_shared<DisturbanceTableCache>();
};

/// True when the scenario's disturbance fits a batch lane (term counts above).
bool fits_batch_lane(const Disturbance& disturbance);

/// Simulates every lane of `batch` (the rig of `options` shared by every lane, each lane's
/// noise from its own measurement stream): the controller (its law, gains, modes, observer,
/// u_max) with the model `model` (what the controller and observer assume) over each
/// lane's true plant, for `options` (record_every must be 0). out.size() == batch.lanes;
/// out[i] is lane i's result (trajectory left empty; nothing allocated).
void simulate_batch(const ScenarioBatch& batch, const ControllerSpec& controller, const PlantParams& model,
                    const SimulationOptions& options, std::span<SimulationResult> out);

/// True when a and b may run as two lanes of one batch: the same law, z' mode, observer
/// kind, u_max, velocity estimator kind and implementation (what a batch shares); their
/// gains, surfaces, observer gains and velocity estimator values may differ (every
/// tunable parameter; sim/controller_dispatch.hpp with_lane_controller).
bool lanes_can_share_batch(const ControllerSpec& a, const ControllerSpec& b);

/// The same with one controller per lane: lane i runs controllers[i] (controllers.size()
/// == batch.lanes, or 1: every lane the same). The lanes' controllers may differ in their
/// tunable parameters only (lanes_can_share_batch);
/// lane i's result is the same bits as a batch that runs
/// controllers[i] on every lane. Throws std::invalid_argument otherwise.
void simulate_batch(const ScenarioBatch& batch, std::span<const ControllerSpec> controllers, const PlantParams& model,
                    const SimulationOptions& options, std::span<SimulationResult> out);

}  // namespace smctune
