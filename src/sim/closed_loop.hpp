#pragma once
// The closed loop plant + DTSMC + observer, statically composed: the hot loop
// of smctune. `plant` is the true system that is integrated; `model` is the plant the
// controller and the observer believe in (the nominal parameters of a study when a
// scenario perturbs m1, L, ...). Their mismatch enters the primary channel as part of the
// lumped disturbance of (25): d_lumped = d + (f1 - f1_model) + (b1 - b1_model) u, which
// the observer estimates and the metrics compare d_hat with. One run:
//
//   for n = 0..N (t_n = n Ts):
//     model terms = model.terms(x)                 (f1, b1, f2, b2), form (1)-(4)
//     d_hat  = observer.estimate(y, x2)
//     u_n    = controller.compute(x, model terms, d_hat)  corrected (29); exact z' may be singular
//     feed Sample(t_n, x, u_n, s1, s2, z, d_lumped(t_n), d_hat) to the metrics
//     integrate [x, y] over [t_n, t_n + Ts] with `substeps` RK4 steps, u_n held
//       x' = (x2, f1 + b1 u + d(t), x4, f2 + b2 u)          (true plant terms)
//       y' = observer.derivative(y, x2, f1_model + b1_model u)
//     stop on non-finite state (non_finite) or |x1| >= fall_limit (fell)
//
// With a rig (options.rig not ideal; sim/rig_settings.hpp) the controller and the
// observer see what the sensors give instead of x, and the plant gets what the actuator
// applies instead of u_n:
//
//     x_hat  = sensor.measure(n, x)                 quantised, noisy, delayed positions,
//                                                   estimated velocities (sim/sensor.hpp)
//     model terms at x_hat; d_hat = observer.estimate(y, x_hat2); u_n = controller(x_hat)
//     actuator.command(u_n)                         delay, rate limit, dead zone (sim/actuator.hpp)
//     integrate: x' = (x2, f1 + b1 F + d, x4, f2 + b2 F), F = u_a(t) + F_f (lag, friction
//                at every stage), y' = observer.derivative(y, x_hat2, f1_m + b1_m u_n), the
//                observer's inputs held over the period (it is sampled like the controller)
//     d_lumped(t_n) = f1 + b1 F + d - (f1_m + b1_m u_n): everything the model misses.
//
// The ideal loop runs the lines above the rig's, unchanged (same bits as before the rig).
//
// A discrete controller (controller.implementation == discrete; control/controller_
// implementation.hpp) keeps its observer out of the RK4 state: y' = 0 there, and after
// the period y_obs <- y_obs + Ts y_obs'(y_obs, x_hat2(t_n), f1_m + b1_m u_n), the Euler
// step an MCU takes (control/observer.hpp euler_step). `external` (T = double only) may
// replace u_n by another implementation's output for the same measurements
// (sim/external_controller.hpp: the exported C controller in the loop); the library's
// controller still runs beside it for the surfaces and d_hat the metrics record.
// The terms computed at t_n are reused as the first RK4 stage; with model == plant the
// model terms are not computed twice. Nothing is allocated unless a trajectory is recorded.
//
// run_closed_loop is that loop written once for a lane type T: double (one scenario,
// simulate_closed_loop below) or an xsimd batch (W scenarios in lock-step, one per lane,
// sim/batch_kernel.hpp). The stops are masks: a lane that stops keeps its status,
// t_end, final state and metrics from that instant, exactly as the scalar run that breaks
// there, while the other lanes go on; the batch ends when no lane is left running.
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "control/decoupled_terminal_smc.hpp"
#include "control/observer.hpp"
#include "model/affine_plant.hpp"
#include "model/plant_description.hpp"
#include "objectives/closed_loop_metrics.hpp"
#include "sim/actuator.hpp"
#include "sim/disturbance.hpp"
#include "sim/external_controller.hpp"
#include "sim/rk4.hpp"
#include "sim/sensor.hpp"
#include "sim/simulation_types.hpp"
#include "util/lane_math.hpp"

// A function (or lambda) the flattened loop below must call rather than inline.
#define SMCTUNE_NOINLINE __attribute__((noinline))

namespace smctune {

/// The default `external` of run_closed_loop: none, u_n is the library controller's.
struct NoExternalController {};

/// What run_closed_loop reports per lane (T = double: one run).
template <class T>
struct LaneRunResult {
  T status;                          // static_cast<double>(SimulationStatus), per lane
  T t_end;                           // s
  PlantState<T> final_state;
  BasicClosedLoopMetrics<T> metrics;
  T steps;                           // RK4 steps taken (a count, exact in a double)
};

/// The loop of the header comment for lane type T. `plant` is the true plant (its
/// parameters may be per lane), `model` the controller's; mismatch: whether they may
/// differ (false: the model's terms are the plant's). `record(n, sample)` is called for
/// every sample taken while every lane is running (the scalar path's trajectory).
/// streams: each lane's measurement-noise stream (used when the rig adds noise).
/// external(n, seen, u_library) -> u_n, when given, is the command applied (header comment).
template <class T, class Plant, class Model, class Controller, class Observer, class Dist, class Record,
          class External = NoExternalController>
LaneRunResult<T> run_closed_loop(const Plant& plant, const Model& model, bool mismatch,
                                                  const Controller& controller, const Observer& observer,
                                                  const Dist& disturbance, const PlantState<T>& x0,
                                                  const SimulationOptions& options, const LaneStreams<T>& streams,
                                                  Record&& record, External&& external = External{}) {
  using std::abs;
  using std::isfinite;
  using Mask = MaskOf<T>;
  constexpr std::size_t no = Observer::dim;
  constexpr std::size_t n_aug = 4 + no;
  using Augmented = std::array<T, n_aug>;
  const auto code = [](SimulationStatus s) { return T(static_cast<double>(s)); };

  const long samples = options.sample_count();
  const double Ts = options.Ts;
  const double h = Ts / options.substeps;
  LaneRunResult<T> result{code(SimulationStatus::completed), T(0.0), x0, {}, T(0.0)};
  BasicClosedLoopMetricsAccumulator<T> metrics(x0, Ts, options.horizon, options.observer_window(), options.metrics);

  Augmented y{};
  for (std::size_t i = 0; i < 4; ++i) y[i] = x0[i];
  {
    const auto y_obs = observer.initial_state(x0[1]);
    for (std::size_t i = 0; i < no; ++i) y[4 + i] = y_obs[i];
  }
  const auto observer_part = [](const Augmented& a) {
    std::array<T, no> o;
    for (std::size_t i = 0; i < no; ++i) o[i] = a[4 + i];
    return o;
  };
  const auto plant_part = [](const Augmented& a) { return PlantState<T>{a[0], a[1], a[2], a[3]}; };
  bool discrete = false;  // the observer advanced by one Euler step per sample, not by RK4
  if constexpr (requires { controller.implementation; })
    discrete = controller.implementation == ControllerImplementation::discrete;

  // d(t) of the last two instants asked for. Per sample period the loop asks for t_n
  // (control and k1), t_n + h/2 twice (k2, k3) and t_n + h (k4, and the next t_n when it
  // is the same double); d is a function of t alone, so a repeat is served from here
  // (the same bits, half the sines of a noise term). A batch disturbance may also have
  // the instants of period n tabulated (evaluate_at; sim/disturbance_table.hpp).
  double memo_t[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  T memo_d[2] = {T(0.0), T(0.0)};
  int memo_next = 0;
  long period = 0;  // the sample period n being computed
  const auto disturbance_at = [&](double t) -> T {
    if (t == memo_t[0]) return memo_d[0];
    if (t == memo_t[1]) return memo_d[1];
    T d;
    if constexpr (requires { disturbance.evaluate_at(period, t); }) d = disturbance.evaluate_at(period, t);
    else d = disturbance.evaluate(t);
    memo_t[memo_next] = t;
    memo_d[memo_next] = d;
    memo_next ^= 1;
    return d;
  };

  T u(0.0);
  // Right-hand side with u held, given the plant terms and d at the stage (the first stage
  // of a sample period reuses the terms and d computed for the control).
  const auto rhs_with = [&](const Augmented& a, const AffineTerms<T>& tm, const AffineTerms<T>& model_tm,
                            const T& d) {
    Augmented dy;
    const T known = tm.f1 + tm.b1 * u;
    dy[0] = a[1];
    dy[1] = known + d;
    dy[2] = a[3];
    dy[3] = tm.f2 + tm.b2 * u;
    if constexpr (no > 0) {
      if (discrete) {
        for (std::size_t i = 0; i < no; ++i) dy[4 + i] = T(0.0);
      } else {
        const auto dobs = observer.derivative(observer_part(a), a[1], T(model_tm.f1 + model_tm.b1 * u));
        for (std::size_t i = 0; i < no; ++i) dy[4 + i] = dobs[i];
      }
    }
    return dy;
  };
  // sin x1 and cos x1 once per state, shared by the plant's and the model's terms.
  const auto rhs = [&](double t, const Augmented& a) {
    const PlantState<T> xa = plant_part(a);
    const auto [s, c] = sin_cos(xa[0]);
    const AffineTerms<T> tm = plant_terms(plant, xa, s, c);
    if constexpr (no > 0) {
      if (mismatch) return rhs_with(a, tm, plant_terms(model, xa, s, c), disturbance_at(t));
    }
    return rhs_with(a, tm, tm, disturbance_at(t));
  };

  // The rig's loop: sensor and actuator state, the observer's inputs held over a period.
  const auto velocity = [&] {  // shared by the lanes, or per lane (the controller's type)
    if constexpr (requires { controller.velocity; }) return controller.velocity;
    else return VelocityEstimatorSettings{};
  }();
  const bool rig = !options.rig.ideal() || velocity.kind != VelocityEstimate::exact;
  BasicSensor<T> sensor(options.rig.measurement, velocity, Ts, streams);
  BasicActuator<T> actuator(options.rig.actuation, options.rig.breakaway_force(), Ts, options.substeps);
  T held_velocity(0.0), held_known(0.0);
  double t_sample = 0.0;
  const double inv_half_step = 2.0 / h;
  const auto rig_rhs_with = [&](const Augmented& a, const AffineTerms<T>& tm, const T& d, int half_step) {
    Augmented dy;
    const T u_a = actuator.applied_at(half_step);
    dy[0] = a[1];
    dy[2] = a[3];
    if (actuator.has_friction()) {
      const auto f = actuator.friction(a[3], tm.f2, tm.b2, u_a);
      const T force = u_a + f.force;
      dy[1] = tm.f1 + tm.b1 * force + d;
      dy[3] = select(f.stuck, T(0.0), T(tm.f2 + tm.b2 * force));  // stuck: x4' = 0 exactly
    } else {
      dy[1] = tm.f1 + tm.b1 * u_a + d;
      dy[3] = tm.f2 + tm.b2 * u_a;
    }
    if constexpr (no > 0) {
      if (discrete) {
        for (std::size_t i = 0; i < no; ++i) dy[4 + i] = T(0.0);
      } else {
        const auto dobs = observer.derivative(observer_part(a), held_velocity, held_known);
        for (std::size_t i = 0; i < no; ++i) dy[4 + i] = dobs[i];
      }
    }
    return dy;
  };
  const auto rig_rhs = [&](double t, const Augmented& a) {
    const PlantState<T> xa = plant_part(a);
    const auto [s, c] = sin_cos(xa[0]);
    const int half_step = static_cast<int>(std::lround((t - t_sample) * inv_half_step));
    return rig_rhs_with(a, plant_terms(plant, xa, s, c), disturbance_at(t), half_step);
  };

  // One sample period of the rig's loop. Not inlined into the (flattened) ideal loop: the
  // rig's stages are compiled once here, with the compiler's own inlining choices, so the
  // paper's loop keeps its code and compile time.
  const auto integrate_rig_period = [&](double t, const AffineTerms<T>& terms, const T& d) SMCTUNE_NOINLINE {
    Augmented next = rk4_step_from(rig_rhs, t, y, h, rig_rhs_with(y, terms, d, 0));
    for (int j = 1; j < options.substeps; ++j) next = rk4_step(rig_rhs, t + j * h, next, h);
    actuator.end_period();
    return next;
  };

  Mask running(true);
  for (long n = 0;; ++n) {
    period = n;
    const double t = static_cast<double>(n) * Ts;
    const PlantState<T> x = plant_part(y);
    const auto [sin_x1, cos_x1] = sin_cos(x[0]);
    const AffineTerms<T> terms = plant_terms(plant, x, sin_x1, cos_x1);
    // The controller's view: x itself, or what the rig's sensors give.
    const PlantState<T> seen = rig ? sensor.measure(n, x) : x;
    if (rig && n == 0) {  // the observer starts from the first estimate, as on the rig
      const auto y_obs = observer.initial_state(seen[1]);
      for (std::size_t i = 0; i < no; ++i) y[4 + i] = y_obs[i];
    }
    AffineTerms<T> model_terms = terms;
    if (rig) {
      const auto [sin_seen, cos_seen] = sin_cos(seen[0]);
      model_terms = plant_terms(model, seen, sin_seen, cos_seen);
    } else if (mismatch) {
      model_terms = plant_terms(model, x, sin_x1, cos_x1);
    }
    const T d_hat = observer.estimate(observer_part(y), seen[1]);
    const auto out = controller.compute(seen, model_terms, d_hat);
    u = out.u;
    if constexpr (!std::is_same_v<std::decay_t<External>, NoExternalController>) u = external(n, seen, u);
    assign_where(running, result.t_end, T(t));
    for (std::size_t i = 0; i < 4; ++i) assign_where(running, result.final_state[i], x[i]);
    const Mask singular = running && out.singular;
    assign_where(singular, result.status, code(SimulationStatus::singular_control));
    running = running && !singular;
    const Mask control_non_finite = running && !(isfinite(u) && isfinite(d_hat));
    assign_where(control_non_finite, result.status, code(SimulationStatus::non_finite));
    running = running && !control_non_finite;
    if (!any(running)) break;
    const T d = disturbance_at(t);
    T d_lumped(0.0);
    T u_applied = u;
    if (!rig) {
      d_lumped = d + (terms.f1 - model_terms.f1) + (terms.b1 - model_terms.b1) * u;
    } else {
      actuator.command(u);
      u_applied = actuator.applied_at(0);
      const T force = actuator.has_friction()
                          ? T(u_applied + actuator.friction(x[3], terms.f2, terms.b2, u_applied).force)
                          : u_applied;
      d_lumped = terms.f1 + terms.b1 * force + d - (model_terms.f1 + model_terms.b1 * u);
      held_velocity = seen[1];
      held_known = model_terms.f1 + model_terms.b1 * u;
      t_sample = t;
    }
    const BasicSample<T> sample{t, x, u, out.surfaces.s1, out.surfaces.s2, out.surfaces.z, d_lumped, d_hat, u_applied};
    metrics.add(sample, n < samples, running);  // u_N at the horizon is never applied
    if (all(running)) record(n, sample);
    if (n == samples) break;

    Augmented next;
    if (rig) {
      next = integrate_rig_period(t, terms, d);
    } else {
      // The first RK4 stage of the sample period reuses `terms`.
      next = rk4_step_from(rhs, t, y, h, rhs_with(y, terms, model_terms, d));
      for (int j = 1; j < options.substeps; ++j) next = rk4_step(rhs, t + j * h, next, h);
    }
    if constexpr (no > 0) {
      if (discrete) {
        const auto obs_next = euler_step(observer, observer_part(y), seen[1], T(model_terms.f1 + model_terms.b1 * u), Ts);
        for (std::size_t i = 0; i < no; ++i) next[4 + i] = obs_next[i];
      }
    }
    // A stopped lane keeps its state (no NaN or denormal arithmetic on stale lanes).
    for (std::size_t i = 0; i < n_aug; ++i) assign_where(running, y[i], next[i]);
    assign_where(running, result.steps, T(result.steps + static_cast<double>(options.substeps)));

    Mask finite(true);
    for (const T& v : y) finite = finite && isfinite(v);
    const Mask state_non_finite = running && !finite;
    assign_where(state_non_finite, result.status, code(SimulationStatus::non_finite));
    assign_where(state_non_finite, result.t_end, T(t + Ts));
    running = running && !state_non_finite;
    const Mask fell = running && abs(y[0]) >= T(options.fall_limit);
    assign_where(fell, result.status, code(SimulationStatus::fell));
    assign_where(fell, result.t_end, T(t + Ts));
    for (std::size_t i = 0; i < 4; ++i) assign_where(fell, result.final_state[i], y[i]);
    running = running && !fell;
    if (!any(running)) break;
  }
  result.metrics = metrics.finish();
  return result;
}

// flatten: inline the loop, the plant, law, observer and metrics into this one function
// (measured with callgrind: the out-of-line plant terms alone cost ~10 % of the
// instructions). The batch kernels flatten their hottest instantiation the same way
// (sim/batch_kernel.hpp run_lanes_flattened: one shared controller, the standard observer,
// widths 16, 8 and 4), the others keep the compiler's own inlining. Not under
// AddressSanitizer either: flattening the instrumented call tree makes gcc spend minutes
// on each instantiation (`make sanitize`), and speed is not what a sanitized build is for.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SMCTUNE_SANITIZED_BUILD 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(SMCTUNE_SANITIZED_BUILD)
#define SMCTUNE_FLATTEN
#else
#define SMCTUNE_FLATTEN [[gnu::flatten]]
#endif
// mismatch: whether model may differ from plant (false: the model's terms are the plant's,
// computed once). external: a controller applied in place of `controller` (nullptr: none;
// sim/external_controller.hpp), a runtime choice so that the loop is instantiated once.
template <UnderactuatedPlant Plant, class Controller, class Observer>
SMCTUNE_FLATTEN SimulationResult simulate_closed_loop(const Plant& plant, const Plant& model, const Controller& controller,
                                      const Observer& observer, const Disturbance& disturbance,
                                      const PlantState<double>& x0, const SimulationOptions& options,
                                      bool mismatch, ExternalController* external = nullptr) {
  SimulationResult result;
  if (options.record_every > 0)
    result.trajectory.reserve(static_cast<std::size_t>(options.sample_count() / options.record_every + 2));
  const auto record = [&](long n, const Sample& sample) {
    if (options.record_every > 0 && n % options.record_every == 0) result.trajectory.push_back(sample);
  };
  const auto command = [external](long n, const PlantState<double>& seen, double u_library) {
    return external ? external->command(n, seen) : u_library;
  };
  const LaneRunResult<double> r =
      run_closed_loop<double>(plant, model, mismatch, controller, observer, disturbance, x0, options,
                              LaneStreams<double>{options.measurement_stream}, record, command);
  result.status = static_cast<SimulationStatus>(static_cast<int>(r.status));
  result.t_end = r.t_end;
  result.final_state = r.final_state;
  result.metrics = r.metrics;
  result.steps = static_cast<long>(r.steps);
  return result;
}

/// The loop with the mismatch found from the plants' parameters where they have params()
/// (else assumed: the model's terms are computed, the same bits when they are the plant's).
template <UnderactuatedPlant Plant, class Controller, class Observer>
SimulationResult simulate_closed_loop(const Plant& plant, const Plant& model, const Controller& controller,
                                      const Observer& observer, const Disturbance& disturbance,
                                      const PlantState<double>& x0, const SimulationOptions& options) {
  bool mismatch = true;
  if constexpr (requires { plant.params() == model.params(); }) mismatch = !(plant.params() == model.params());
  return simulate_closed_loop(plant, model, controller, observer, disturbance, x0, options, mismatch);
}

/// The loop with a controller that knows the plant exactly (model = plant).
template <UnderactuatedPlant Plant, class Controller, class Observer>
SimulationResult simulate_closed_loop(const Plant& plant, const Controller& controller, const Observer& observer,
                                      const Disturbance& disturbance, const PlantState<double>& x0,
                                      const SimulationOptions& options) {
  return simulate_closed_loop(plant, plant, controller, observer, disturbance, x0, options);
}

}  // namespace smctune
