#pragma once
// One closed-loop simulation from runtime choices (plant, law, z' mode, observer): the
// entry point of everything above the simulator. The choices are dispatched once to the
// statically composed loop of sim/closed_loop.hpp, so the hot loop has no virtual calls.
#include <limits>
#include <optional>

#include "control/controller_implementation.hpp"
#include "control/observer.hpp"
#include "control/reaching_gains.hpp"
#include "control/sliding_surfaces.hpp"
#include "control/velocity_estimator.hpp"
#include "control/zdot_mode.hpp"
#include "model/plant_params.hpp"
#include "sim/disturbance.hpp"
#include "sim/simulation_types.hpp"

namespace smctune {

struct ControllerSpec {
  LawKind law = LawKind::pdprl;
  ReachingGains gains;
  SurfaceParams surfaces;
  ZdotMode zdot = ZdotMode::neglect;
  ObserverKind observer = ObserverKind::standard;
  ObserverGains observer_gains;
  double u_max = std::numeric_limits<double>::infinity();  // actuator limit (units of u)
  VelocityEstimatorSettings velocity;  // x2, x4 from measured positions on a rig ([rig] velocity keys)
  ControllerImplementation implementation = ControllerImplementation::continuous;  // [controller] implementation

  /// The first broken rule of its parameters (docs/parameters.md), keyed by their study
  /// names: the gains' (ReachingGains), the surfaces' (SurfaceParams), the observer's
  /// (ObserverGains), u_max > 0 (+inf: none), the velocity estimator's.
  Validation Validate() const;
};

struct ClosedLoopSpec {
  PlantParams plant;                        // the true plant, integrated
  std::optional<PlantParams> model;         // what the controller and observer assume
                                            // (nominal parameters); unset: the true plant
  ControllerSpec controller;
  PlantState<double> x0{};
  Disturbance disturbance;
  SimulationOptions options;
};

SimulationResult simulate(const ClosedLoopSpec& spec);

class ExternalController;  // sim/external_controller.hpp

/// simulate(spec) with `external` applied in place of spec.controller at every sample
/// (nullptr: simulate(spec)); spec.controller still runs beside it for the metrics'
/// surfaces and d_hat. The scalar loop, same options otherwise.
SimulationResult simulate_with_external(const ClosedLoopSpec& spec, ExternalController* external);

}  // namespace smctune
