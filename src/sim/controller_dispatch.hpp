#pragma once
// The runtime controller choices of a ControllerSpec (law, z' mode, observer) turned into
// the static types of the closed loop, once per run: f(controller, observer) is called
// with DecoupledTerminalSmc<Law, Mode> and the observer type, so the loop of
// sim/closed_loop.hpp has no virtual call and no branch on a choice.
#include <utility>

#include "control/decoupled_terminal_smc.hpp"
#include "control/observer.hpp"
#include "control/reaching_gains.hpp"
#include "sim/simulation.hpp"

namespace smctune {

template <class F>
decltype(auto) with_static_controller(const ControllerSpec& c, F&& f) {
  return with_reaching_law(c.law, c.gains, [&](const auto& law) -> decltype(auto) {
    using Law = std::decay_t<decltype(law)>;
    const auto with_controller = [&](const auto& controller) -> decltype(auto) {
      switch (c.observer) {
        case ObserverKind::none: return f(controller, NoObserver{});
        case ObserverKind::printed: return f(controller, PrintedSuperTwistingObserver{c.observer_gains});
        case ObserverKind::standard: break;
      }
      return f(controller, SuperTwistingObserver{c.observer_gains});
    };
    if (c.zdot == ZdotMode::exact)
      return with_controller(DecoupledTerminalSmc<Law, ZdotMode::exact>{c.surfaces, law, c.u_max, c.velocity, c.implementation});
    return with_controller(DecoupledTerminalSmc<Law, ZdotMode::neglect>{c.surfaces, law, c.u_max, c.velocity, c.implementation});
  });
}

}  // namespace smctune
