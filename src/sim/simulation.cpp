#include "sim/simulation.hpp"

#include <stdexcept>
#include <type_traits>
#include <variant>

#include "control/decoupled_terminal_smc.hpp"
#include "sim/closed_loop.hpp"

namespace smctune {
namespace {

template <class Plant, class Law>
SimulationResult run_with_law(const Plant& plant, const Plant& model, const Law& law, const ClosedLoopSpec& spec) {
  const ControllerSpec& c = spec.controller;
  const auto run = [&](const auto& controller) -> SimulationResult {
    switch (c.observer) {
      case ObserverKind::none:
        return simulate_closed_loop(plant, model, controller, NoObserver{}, spec.disturbance, spec.x0, spec.options);
      case ObserverKind::printed:
        return simulate_closed_loop(plant, model, controller, PrintedSuperTwistingObserver{c.observer_gains},
                                    spec.disturbance, spec.x0, spec.options);
      case ObserverKind::standard: break;
    }
    return simulate_closed_loop(plant, model, controller, SuperTwistingObserver{c.observer_gains}, spec.disturbance,
                                spec.x0, spec.options);
  };
  if (c.zdot == ZdotMode::exact) return run(DecoupledTerminalSmc<Law, ZdotMode::exact>{c.surfaces, law, c.u_max, c.velocity});
  return run(DecoupledTerminalSmc<Law, ZdotMode::neglect>{c.surfaces, law, c.u_max, c.velocity});
}

}  // namespace

SimulationResult simulate(const ClosedLoopSpec& spec) {
  const PlantModel plant = make_plant(spec.plant);
  return std::visit(
      [&](const auto& p) {
        using P = std::decay_t<decltype(p)>;
        const PlantParams& m = spec.model.value_or(spec.plant);
        if (m.kind != spec.plant.kind) throw std::invalid_argument("model: expected the plant's type, got another plant type");
        const P model({m.g, m.L, m.m1, m.m2});
        return with_reaching_law(spec.controller.law, spec.controller.gains,
                                 [&](const auto& law) { return run_with_law(p, model, law, spec); });
      },
      plant);
}

std::string_view to_string(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::completed: return "completed";
    case SimulationStatus::non_finite: return "non_finite";
    case SimulationStatus::fell: return "fell";
    case SimulationStatus::singular_control: return "singular_control";
  }
  return "?";
}

}  // namespace smctune
