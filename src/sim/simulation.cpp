#include "sim/simulation.hpp"

#include <stdexcept>

#include "sim/plant_registry.hpp"

namespace smctune {

SimulationResult simulate(const ClosedLoopSpec& spec) { return simulate_with_external(spec, nullptr); }

SimulationResult simulate_with_external(const ClosedLoopSpec& spec, ExternalController* external) {
  const PlantParams& model = spec.model.value_or(spec.plant);
  if (model.type != spec.plant.type) throw std::invalid_argument("model: expected the plant's type, got another plant type");
  return registered_plant(spec.plant.type)
      .simulate(spec.plant, model, spec.controller, spec.disturbance, spec.x0, spec.options, external);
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
