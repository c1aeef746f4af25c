#pragma once
// The body of the batch backend for one instruction set A (xsimd arch type), included
// only by the per-width translation units batch_kernel_*.cpp, each compiled with its own
// -m flags. Everything here is a template on A (through the lane type), so no out-of-line
// function compiled with wide instructions is shared with, and could be picked by the
// linker for, the code every x86-64 runs (checked with nm, docs/batch-backend.md).
//
// It loads a ScenarioBatch into xsimd batches (per-lane plant parameters, x0, disturbance terms),
// dispatches the runtime controller choices to the static types (one controller for every
// lane, or one per lane with the gains as lanes, sim/controller_dispatch.hpp), runs the one loop of
// sim/closed_loop.hpp with T = xsimd::batch<double, A>, and stores lane i's outcome.
#include <xsimd/xsimd.hpp>

#include <algorithm>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "sim/batch_simulation.hpp"
#include "sim/closed_loop.hpp"
#include "sim/controller_dispatch.hpp"
#include "sim/register_plant.hpp"
#include "util/lane_pair.hpp"
#include "util/vector_math.hpp"

namespace smctune::batch_detail {

/// Width 16: two AVX-512 registers per lane type (util/lane_pair.hpp), an "instruction
/// set" of its own for the templates below.
struct avx512bw_pair {};

/// The lane type of instruction set A: an xsimd batch, or a pair of them.
template <class A>
struct LaneTypeOf {
  using type = xsimd::batch<double, A>;
};
template <>
struct LaneTypeOf<avx512bw_pair> {
  using type = LanePair<xsimd::batch<double, xsimd::avx512bw>>;
};
template <class A>
using Lanes = typename LaneTypeOf<A>::type;

/// The disturbance of every lane as a sum of SoA terms (same order as each lane's own).
template <class A>
struct BatchDisturbance {
  using T = Lanes<A>;
  T constant;
  std::span<const DisturbanceStepTerm<T>> steps;
  std::span<const DisturbanceSineTerm<T>> sines;
  const DisturbanceTable* table = nullptr;  // d at the loop's instants (nullptr: none)
  T evaluate(double t) const { return sum_disturbance(t, constant, steps, sines); }
  /// d at instant t of sample period n: the table's entry (the same bits) where it has one.
  T evaluate_at(long n, double t) const {
    if (table != nullptr)
      if (const double* v = table->find(n, t)) return T::load_unaligned(v);
    return evaluate(t);
  }
};


template <class A>
[[gnu::always_inline]] inline Lanes<A> load(const std::vector<double>& v, std::size_t offset = 0) {
  return Lanes<A>::load_unaligned(v.data() + offset);
}

template <class A, class Plant, class Model, class Controller, class Observer>
inline void run_lanes(const ScenarioBatch& b, const Plant& plant, const Model& model, bool mismatch,
                      const Controller& controller, const Observer& observer, const BatchDisturbance<A>& disturbance,
                      const SimulationOptions& options, std::span<SimulationResult> out) {
  using T = Lanes<A>;
  constexpr std::size_t W = T::size;
  const PlantState<T> x0{load<A>(b.x0[0]), load<A>(b.x0[1]), load<A>(b.x0[2]), load<A>(b.x0[3])};
  LaneStreams<T> streams{};
  for (std::size_t lane = 0; lane < W; ++lane) streams[lane] = b.measurement_stream[lane];
  const LaneRunResult<T> r = run_closed_loop<T>(plant, model, mismatch, controller, observer, disturbance, x0, options,
                                                streams, [](long, const BasicSample<T>&) {});
  alignas(64) double status[W], t_end[W], steps[W], state[4][W];
  r.status.store_unaligned(status);
  r.t_end.store_unaligned(t_end);
  r.steps.store_unaligned(steps);
  for (std::size_t i = 0; i < 4; ++i) r.final_state[i].store_unaligned(state[i]);
  BasicClosedLoopMetrics<T> batch_metrics = r.metrics;
  for (int lane = 0; lane < b.lanes; ++lane) {
    SimulationResult& o = out[static_cast<std::size_t>(lane)];
    o.status = static_cast<SimulationStatus>(static_cast<int>(status[lane]));
    o.t_end = t_end[lane];
    o.steps = static_cast<long>(steps[lane]);
    for (std::size_t i = 0; i < 4; ++i) o.final_state[i] = state[i][lane];
    ClosedLoopMetrics m;
    ClosedLoopMetrics::for_each_field(m, batch_metrics, [lane](double& dst, const T& src) {
      alignas(64) double v[W];
      src.store_unaligned(v);
      dst = v[lane];
    });
    o.metrics = m;
  }
}

/// run_lanes with everything it calls inlined into one function: the plant terms, the RK4
/// stages, the controller, the observer and the metrics (each of them an out-of-line call
/// otherwise, whose vector arguments pass through memory). Measured in `smctune bench`
/// (paper scenario, 8 lanes): about 24 % more simulations per second, the same bits (no
/// operation changes, the kernels fuse no multiply-add either way). It costs compile time
/// (every instantiation flattened: a width-8 kernel file 16.8 s -> 66 s), so only the
/// instantiations the studies' full batches run are: one controller with its gains as
/// doubles, the standard observer (either z' mode, every law), at widths 16, 8 and 4 (width 2,
/// SSE2, is the sanitized build's and the fallback of CPUs without AVX2): a width-8 kernel
/// file 19 s -> 24 s. The rig's sample period stays out of line (sim/closed_loop.hpp
/// integrate_rig_period; flattening it too: make run's tune about 5 % faster, the kernel
/// files another 12 s each). docs/batch-backend.md "One function per loop".
template <class A, class Plant, class Model, class Controller, class Observer>
SMCTUNE_FLATTEN SMCTUNE_NOINLINE void run_lanes_flattened(const ScenarioBatch& b, const Plant& plant, const Model& model,
                                                          bool mismatch, const Controller& controller,
                                                          const Observer& observer,
                                                          const BatchDisturbance<A>& disturbance,
                                                          const SimulationOptions& options,
                                                          std::span<SimulationResult> out) {
  run_lanes<A>(b, plant, model, mismatch, controller, observer, disturbance, options, out);
}

/// simulate_batch for plant type P and instruction set A (b.width == the batch size of A).
template <class A, template <class> class P>
void simulate_batch_kernel(const ScenarioBatch& b, std::span<const ControllerSpec> c, const PlantParams& m,
                           const SimulationOptions& options, std::span<SimulationResult> out) {
  using T = Lanes<A>;
  constexpr std::size_t W = T::size;
  constexpr std::size_t N = P<double>::parameters.size();
  DisturbanceStepTerm<T> steps[max_batch_steps];
  DisturbanceSineTerm<T> sines[max_batch_sines];
  for (std::size_t j = 0; j < b.step_count; ++j)
    steps[j] = {load<A>(b.step_t, j * W), load<A>(b.step_value, j * W), load<A>(b.step_present, j * W) > T(0.0)};
  for (std::size_t j = 0; j < b.sine_count; ++j)
    sines[j] = {load<A>(b.sine_amplitude, j * W), load<A>(b.sine_omega, j * W), load<A>(b.sine_phase, j * W),
                load<A>(b.sine_present, j * W) > T(0.0)};
  BatchDisturbance<A> disturbance{load<A>(b.constant), {steps, b.step_count}, {sines, b.sine_count}};
  // The sines tabulated once per batch by this kernel (so at its width's bits), then looked up.
  if (b.sine_count > 0 && b.disturbance_table)
    disturbance.table = b.disturbance_table->get(options, static_cast<int>(W), [&](DisturbanceTable& table) {
      for (std::size_t i = 0; i < table.times.size(); ++i)
        disturbance.evaluate(table.times[i]).store_unaligned(&table.values[i * W]);
    });
  // The true plant per lane (parameter k of lane i at parameters[k * W + i]); the model shared.
  std::array<T, N> lane_values;
  bool mismatch = false;
  for (std::size_t k = 0; k < N; ++k) {
    lane_values[k] = load<A>(b.parameters, k * W);
    for (int lane = 0; lane < b.lanes; ++lane) mismatch = mismatch || b.parameters[k * W + static_cast<std::size_t>(lane)] != m.values[k];
  }
  std::array<double, N> model_values;
  for (std::size_t k = 0; k < N; ++k) model_values[k] = m.values[k];
  const P<T> plant(lane_values);
  const P<double> model(model_values);
  // One controller for every lane: its gains as doubles (the common case: every full batch
  // of an evaluation). One per lane: the gains as lanes, the choices shared (a generation's
  // candidates side by side), the same bits per lane; its own instantiation, since gains
  // held as lanes cost about 3.5 % of the rig loop's speed (smctune bench, measured).
  const auto run = [&](const auto& controller, const auto& observer) {
    run_lanes<A>(b, plant, model, mismatch, controller, observer, disturbance, options, out);
  };
  // One shared controller: its hottest choices run flattened (run_lanes_flattened).
  const auto run_flattened = [&](const auto& controller, const auto& observer) {
    using Observer = std::decay_t<decltype(observer)>;
    if constexpr (W >= 4 && std::is_same_v<Observer, SuperTwistingObserver>)
      run_lanes_flattened<A>(b, plant, model, mismatch, controller, observer, disturbance, options, out);
    else run(controller, observer);
  };
  if (c.size() == 1) with_static_controller(c.front(), run_flattened);
  else with_lane_controller<T>(c, run);
}

/// The instruction set of each width (the widths of sim/batch_simulation.hpp).
template <int W>
struct ArchOfWidth;
template <>
struct ArchOfWidth<16> {
  using type = avx512bw_pair;
};
template <>
struct ArchOfWidth<8> {
  using type = xsimd::avx512bw;
};
template <>
struct ArchOfWidth<4> {
  using type = xsimd::fma3<xsimd::avx2>;
};
template <>
struct ArchOfWidth<2> {
  using type = xsimd::sse2;
};

}  // namespace smctune::batch_detail

namespace smctune {

// The definition of register_plant.hpp's declaration, instantiated by each generated
// per-width translation unit (cmake/plant_batch_kernel.cpp.in) for its plant and width.
template <template <class> class P, int W>
void plant_batch_kernel(const ScenarioBatch& batch, std::span<const ControllerSpec> controllers,
                        const PlantParams& model, const SimulationOptions& options, std::span<SimulationResult> out) {
  batch_detail::simulate_batch_kernel<typename batch_detail::ArchOfWidth<W>::type, P>(batch, controllers, model,
                                                                                    options, out);
}

}  // namespace smctune
