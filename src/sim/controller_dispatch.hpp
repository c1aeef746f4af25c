#pragma once
// The runtime controller choices of a ControllerSpec (law, z' mode, observer) turned into
// the static types of the closed loop, once per run: f(controller, observer) is called
// with DecoupledTerminalSmc<Law, Mode> and the observer type, so the loop of
// sim/closed_loop.hpp has no virtual call and no branch on a choice.
//
// with_lane_controller<T> does the same for a batch lane type T whose lanes may run
// different controllers (a generation's candidates on one scenario, sim/batch_kernel.hpp):
// the gains, surfaces, observer gains and velocity estimator values become T (lane l
// holds controllers[l]'s), the choices and the rest (law, z' mode, observer kind, u_max,
// velocity estimator kind, implementation) are controllers[0]'s, which every lane must share
// (lanes_can_share_batch, sim/batch_simulation.hpp). Every operation on a gain is lane by
// lane, so a lane's bits are those of the same controller shared by all lanes.
#include <cstddef>
#include <span>
#include <utility>

#include "control/decoupled_terminal_smc.hpp"
#include "control/observer.hpp"
#include "control/reaching_gains.hpp"
#include "sim/simulation.hpp"
#include "util/lane_math.hpp"

namespace smctune {

/// f(controller, observer) for the choices of `c` with gains, surfaces, observer gains and
/// velocity estimator values of type G (double: c's own; a batch: with_lane_controller's).
template <class G, class F>
decltype(auto) with_controller_choices(const ControllerSpec& c, const BasicReachingGains<G>& gains,
                                       const BasicSurfaceParams<G>& surfaces,
                                       const BasicObserverGains<G>& observer_gains,
                                       const BasicVelocityEstimatorSettings<G>& velocity, F&& f) {
  return with_reaching_law(c.law, gains, [&](const auto& law) -> decltype(auto) {
    using Law = std::decay_t<decltype(law)>;
    const auto with_controller = [&](const auto& controller) -> decltype(auto) {
      switch (c.observer) {
        case ObserverKind::none: return f(controller, NoObserver{});
        case ObserverKind::printed: return f(controller, BasicPrintedSuperTwistingObserver<G>{observer_gains});
        case ObserverKind::standard: break;
      }
      return f(controller, BasicSuperTwistingObserver<G>{observer_gains});
    };
    if (c.zdot == ZdotMode::exact)
      return with_controller(
          DecoupledTerminalSmc<Law, ZdotMode::exact, G>{surfaces, law, c.u_max, velocity, c.implementation});
    return with_controller(
        DecoupledTerminalSmc<Law, ZdotMode::neglect, G>{surfaces, law, c.u_max, velocity, c.implementation});
  });
}

template <class F>
decltype(auto) with_static_controller(const ControllerSpec& c, F&& f) {
  return with_controller_choices<double>(c, c.gains, c.surfaces, c.observer_gains, c.velocity, std::forward<F>(f));
}

/// Lane l of the result: field(controllers[l]), or controllers[0]'s for the lanes past
/// controllers.size() (a batch's padding lanes, or one controller for every lane).
template <class T, class Field>
T controller_lanes(std::span<const ControllerSpec> controllers, Field field) {
  constexpr std::size_t W = lane_count<T>();
  alignas(64) double v[W];
  for (std::size_t l = 0; l < W; ++l) v[l] = field(controllers[l < controllers.size() ? l : 0]);
  return from_lanes<T>(v);
}

/// f(controller, observer) with the per-lane controller of the header comment.
/// controllers: 1 to lane_count<T>() specs that lanes_can_share_batch with the first.
template <class T, class F>
decltype(auto) with_lane_controller(std::span<const ControllerSpec> controllers, F&& f) {
  // Lane l of field `field` of member `part` (gains, surfaces, ...) of each controller.
  const auto lanes = [&](auto part, auto field) {
    return controller_lanes<T>(controllers, [part, field](const ControllerSpec& c) { return (c.*part).*field; });
  };
  constexpr auto g = &ControllerSpec::gains;
  constexpr auto s = &ControllerSpec::surfaces;
  constexpr auto o = &ControllerSpec::observer_gains;
  constexpr auto v = &ControllerSpec::velocity;
  const BasicReachingGains<T> gains{.k = lanes(g, &ReachingGains::k),
                                    .k1 = lanes(g, &ReachingGains::k1),
                                    .k2 = lanes(g, &ReachingGains::k2),
                                    .eps1 = lanes(g, &ReachingGains::eps1),
                                    .eps2 = lanes(g, &ReachingGains::eps2),
                                    .alpha1 = lanes(g, &ReachingGains::alpha1),
                                    .alpha2 = lanes(g, &ReachingGains::alpha2),
                                    .beta1 = lanes(g, &ReachingGains::beta1),
                                    .beta2 = lanes(g, &ReachingGains::beta2),
                                    .r = lanes(g, &ReachingGains::r),
                                    .r1 = lanes(g, &ReachingGains::r1)};
  const BasicSurfaceParams<T> surfaces{.lambda1 = lanes(s, &SurfaceParams::lambda1),
                                       .lambda2 = lanes(s, &SurfaceParams::lambda2),
                                       .gamma1 = lanes(s, &SurfaceParams::gamma1),
                                       .gamma2 = lanes(s, &SurfaceParams::gamma2),
                                       .p = lanes(s, &SurfaceParams::p),
                                       .phi_s = lanes(s, &SurfaceParams::phi_s)};
  const BasicObserverGains<T> observer_gains{.obs_a = lanes(o, &ObserverGains::obs_a),
                                             .obs_b = lanes(o, &ObserverGains::obs_b)};
  const BasicVelocityEstimatorSettings<T> velocity{.kind = controllers.front().velocity.kind,
                                                   .tau = lanes(v, &VelocityEstimatorSettings::tau),
                                                   .levant_lambda0 = lanes(v, &VelocityEstimatorSettings::levant_lambda0),
                                                   .levant_lambda1 = lanes(v, &VelocityEstimatorSettings::levant_lambda1),
                                                   .levant_L1 = lanes(v, &VelocityEstimatorSettings::levant_L1),
                                                   .levant_L3 = lanes(v, &VelocityEstimatorSettings::levant_L3)};
  return with_controller_choices<T>(controllers.front(), gains, surfaces, observer_gains, velocity, std::forward<F>(f));
}

}  // namespace smctune
