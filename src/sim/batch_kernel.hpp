#pragma once
// The body of the batch backend for one instruction set A (xsimd arch type), included
// only by the per-width translation units batch_kernel_*.cpp, each compiled with its own
// -m flags. Everything here is a template on A (through the lane type), so no out-of-line
// function compiled with wide instructions is shared with, and could be picked by the
// linker for, the code every x86-64 runs (checked with nm, docs/batch-backend.md).
//
// It loads a ScenarioBatch into xsimd batches (per-lane plant, x0, disturbance terms),
// dispatches the runtime controller choices to the static types, runs the one loop of
// sim/closed_loop.hpp with T = xsimd::batch<double, A>, and stores lane i's outcome.
#include <xsimd/xsimd.hpp>

#include <algorithm>
#include <span>
#include <stdexcept>
#include <vector>

#include "control/decoupled_terminal_smc.hpp"
#include "control/reaching_gains.hpp"
#include "sim/batch_simulation.hpp"
#include "sim/closed_loop.hpp"
#include "util/vector_math.hpp"

namespace smctune::batch_detail {

template <class A>
using Lanes = xsimd::batch<double, A>;

/// The disturbance of every lane as a sum of SoA terms (same order as each lane's own).
template <class A>
struct BatchDisturbance {
  using T = Lanes<A>;
  T constant;
  std::span<const DisturbanceStepTerm<T>> steps;
  std::span<const DisturbanceSineTerm<T>> sines;
  T evaluate(double t) const { return sum_disturbance(t, constant, steps, sines); }
};


template <class A>
[[gnu::always_inline]] inline Lanes<A> load(const std::vector<double>& v, std::size_t offset = 0) {
  return Lanes<A>::load_unaligned(v.data() + offset);
}

template <class A, class Plant, class Model, class Controller, class Observer>
[[gnu::always_inline]] inline void run_lanes(const ScenarioBatch& b, const Plant& plant, const Model& model, bool mismatch,
                                             const Controller& controller, const Observer& observer,
                                             const BatchDisturbance<A>& disturbance, const SimulationOptions& options,
                                             std::span<SimulationResult> out) {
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

template <class A, class Plant, class Model, class Law>
[[gnu::always_inline]] inline void with_modes(const ScenarioBatch& b, const Plant& plant, const Model& model, bool mismatch,
                                              const ControllerSpec& c, const Law& law,
                                              const BatchDisturbance<A>& disturbance, const SimulationOptions& options,
                                              std::span<SimulationResult> out) {
  const auto with_controller = [&](const auto& controller) {
    switch (c.observer) {
      case ObserverKind::none:
        run_lanes<A>(b, plant, model, mismatch, controller, NoObserver{}, disturbance, options, out);
        return;
      case ObserverKind::printed:
        run_lanes<A>(b, plant, model, mismatch, controller, PrintedSuperTwistingObserver{c.observer_gains}, disturbance,
                     options, out);
        return;
      case ObserverKind::standard: break;
    }
    run_lanes<A>(b, plant, model, mismatch, controller, SuperTwistingObserver{c.observer_gains}, disturbance, options,
                 out);
  };
  if (c.zdot == ZdotMode::exact) with_controller(DecoupledTerminalSmc<Law, ZdotMode::exact>{c.surfaces, law, c.u_max, c.velocity});
  else with_controller(DecoupledTerminalSmc<Law, ZdotMode::neglect>{c.surfaces, law, c.u_max, c.velocity});
}

/// simulate_batch for instruction set A (b.width == the batch size of A).
template <class A>
void simulate_batch_kernel(const ScenarioBatch& b, const ControllerSpec& c, const PlantParams& m,
                                            const SimulationOptions& options, std::span<SimulationResult> out) {
  using T = Lanes<A>;
  constexpr std::size_t W = T::size;
  DisturbanceStepTerm<T> steps[max_batch_steps];
  DisturbanceSineTerm<T> sines[max_batch_sines];
  for (std::size_t j = 0; j < b.step_count; ++j)
    steps[j] = {load<A>(b.step_t, j * W), load<A>(b.step_value, j * W), load<A>(b.step_present, j * W) > T(0.0)};
  for (std::size_t j = 0; j < b.sine_count; ++j)
    sines[j] = {load<A>(b.sine_amplitude, j * W), load<A>(b.sine_omega, j * W), load<A>(b.sine_phase, j * W),
                load<A>(b.sine_present, j * W) > T(0.0)};
  const BatchDisturbance<A> disturbance{load<A>(b.constant), {steps, b.step_count}, {sines, b.sine_count}};
  bool mismatch = false;
  for (int lane = 0; lane < b.lanes; ++lane)
    mismatch = mismatch || b.g[lane] != m.g || b.L[lane] != m.L || b.m1[lane] != m.m1 || b.m2[lane] != m.m2;
  const auto run_plant = [&](const auto& plant, const auto& model) {
    with_reaching_law(c.law, c.gains, [&](const auto& law) {
      with_modes<A>(b, plant, model, mismatch, c, law, disturbance, options, out);
    });
  };
  if (b.kind == PlantKind::overhead_crane) {
    const BasicOverheadCrane<T> plant({load<A>(b.g), load<A>(b.L), load<A>(b.m1), load<A>(b.m2)});
    run_plant(plant, OverheadCrane({m.g, m.L, m.m1, m.m2}));
  } else {
    const BasicCartPendulum<T> plant({load<A>(b.g), load<A>(b.L), load<A>(b.m1), load<A>(b.m2)});
    run_plant(plant, CartPendulum({m.g, m.L, m.m1, m.m2}));
  }
}

}  // namespace smctune::batch_detail
