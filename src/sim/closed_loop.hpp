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
// The terms computed at t_n are reused as the first RK4 stage; with model == plant the
// model terms are not computed twice. Nothing is allocated unless a trajectory is recorded.
#include <array>
#include <cmath>
#include <cstddef>

#include "control/decoupled_terminal_smc.hpp"
#include "control/observer.hpp"
#include "model/affine_plant.hpp"
#include "objectives/closed_loop_metrics.hpp"
#include "sim/disturbance.hpp"
#include "sim/rk4.hpp"
#include "sim/simulation_types.hpp"

namespace smctune {

// flatten: inline the plant, law, observer and metrics into this one loop (measured with
// callgrind: the out-of-line plant terms alone cost ~10 % of the instructions). Not under
// AddressSanitizer: flattening the instrumented call tree makes gcc spend minutes on each
// instantiation (`make sanitize`), and speed is not what a sanitized build is for.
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
template <UnderactuatedPlant Plant, class Controller, class Observer>
SMCTUNE_FLATTEN SimulationResult simulate_closed_loop(const Plant& plant, const Plant& model,
                                                       const Controller& controller, const Observer& observer,
                                                       const Disturbance& disturbance, const PlantState<double>& x0,
                                                       const SimulationOptions& options) {
  const bool mismatch = !(plant.params() == model.params());
  constexpr std::size_t no = Observer::dim;
  constexpr std::size_t n_aug = 4 + no;
  using Augmented = std::array<double, n_aug>;

  const long samples = options.sample_count();
  const double Ts = options.Ts;
  const double h = Ts / options.substeps;
  SimulationResult result;
  ClosedLoopMetricsAccumulator metrics(x0, Ts, options.horizon, options.observer_window(), options.metrics);
  if (options.record_every > 0) result.trajectory.reserve(static_cast<std::size_t>(samples / options.record_every + 2));

  Augmented y{};
  for (std::size_t i = 0; i < 4; ++i) y[i] = x0[i];
  {
    const auto y_obs = observer.initial_state(x0[1]);
    for (std::size_t i = 0; i < no; ++i) y[4 + i] = y_obs[i];
  }
  const auto observer_part = [](const Augmented& a) {
    std::array<double, no> o;
    for (std::size_t i = 0; i < no; ++i) o[i] = a[4 + i];
    return o;
  };
  const auto plant_part = [](const Augmented& a) { return PlantState<double>{a[0], a[1], a[2], a[3]}; };

  double u = 0.0;
  // Right-hand side with u held, given the plant terms and d at the stage (the first stage
  // of a sample period reuses the terms and d computed for the control).
  const auto rhs_with = [&](const Augmented& a, const AffineTerms<double>& tm, const AffineTerms<double>& model_tm,
                            double d) {
    Augmented dy;
    const double known = tm.f1 + tm.b1 * u;
    dy[0] = a[1];
    dy[1] = known + d;
    dy[2] = a[3];
    dy[3] = tm.f2 + tm.b2 * u;
    if constexpr (no > 0) {
      const auto dobs = observer.derivative(observer_part(a), a[1], model_tm.f1 + model_tm.b1 * u);
      for (std::size_t i = 0; i < no; ++i) dy[4 + i] = dobs[i];
    }
    return dy;
  };
  const auto rhs = [&](double t, const Augmented& a) {
    const PlantState<double> xa = plant_part(a);
    const AffineTerms<double> tm = plant.terms(xa);
    if constexpr (no > 0) {
      if (mismatch) return rhs_with(a, tm, model.terms(xa), disturbance.evaluate(t));
    }
    return rhs_with(a, tm, tm, disturbance.evaluate(t));
  };

  long steps = 0;
  for (long n = 0;; ++n) {
    const double t = static_cast<double>(n) * Ts;
    const PlantState<double> x = plant_part(y);
    const AffineTerms<double> terms = plant.terms(x);
    const AffineTerms<double> model_terms = mismatch ? model.terms(x) : terms;
    const double d_hat = observer.estimate(observer_part(y), x[1]);
    const ControlOutput out = controller.compute(x, model_terms, d_hat);
    u = out.u;
    result.t_end = t;
    result.final_state = x;
    if (out.singular) {
      result.status = SimulationStatus::singular_control;
      break;
    }
    if (!std::isfinite(u) || !std::isfinite(d_hat)) {
      result.status = SimulationStatus::non_finite;
      break;
    }
    const double d = disturbance.evaluate(t);
    const double d_lumped = d + (terms.f1 - model_terms.f1) + (terms.b1 - model_terms.b1) * u;
    const Sample sample{t, x, u, out.surfaces.s1, out.surfaces.s2, out.surfaces.z, d_lumped, d_hat};
    metrics.add(sample, n < samples);  // u_N at the horizon is never applied
    if (options.record_every > 0 && n % options.record_every == 0) result.trajectory.push_back(sample);
    if (n == samples) break;

    // The first RK4 stage of the sample period reuses `terms`.
    y = rk4_step_from(rhs, t, y, h, rhs_with(y, terms, model_terms, d));
    for (int j = 1; j < options.substeps; ++j) y = rk4_step(rhs, t + j * h, y, h);
    steps += options.substeps;

    bool finite = true;
    for (double v : y) finite = finite && std::isfinite(v);
    if (!finite) {
      result.status = SimulationStatus::non_finite;
      result.t_end = t + Ts;
      break;
    }
    if (std::abs(y[0]) >= options.fall_limit) {
      result.status = SimulationStatus::fell;
      result.t_end = t + Ts;
      result.final_state = plant_part(y);
      break;
    }
  }
  result.steps = steps;
  result.metrics = metrics.finish();
  return result;
}

/// The loop with a controller that knows the plant exactly (model = plant).
template <UnderactuatedPlant Plant, class Controller, class Observer>
SimulationResult simulate_closed_loop(const Plant& plant, const Controller& controller, const Observer& observer,
                                      const Disturbance& disturbance, const PlantState<double>& x0,
                                      const SimulationOptions& options) {
  return simulate_closed_loop(plant, plant, controller, observer, disturbance, x0, options);
}

}  // namespace smctune
