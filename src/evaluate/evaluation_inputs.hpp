#pragma once
// Everything an Evaluator is built from, as typed values (study/ fills it from a study
// file: evaluation_inputs(study, set)). The scenario set is resolved from `scenarios`
// around `base` with `seed`; the controller assumes the nominal plant base.plant while
// each scenario perturbs the true plant.
#include <cstdint>
#include <string>
#include <vector>

#include "evaluate/evaluator_backend.hpp"
#include "evaluate/objective_spec.hpp"
#include "scenario/scenario_set.hpp"
#include "sim/simulation.hpp"

namespace smctune {

struct EvaluationInputs {
  ScenarioSetSpec scenarios;        // the study's [scenarios]
  std::string scenario_set;         // the set to evaluate; empty: the default
  ScenarioBase base;                // the study's own scenario (nominal plant, x0, Ts, disturbance)
  std::uint64_t seed = 1;           // the study's seed (random axes, noise streams)
  ControllerSpec baseline;          // the study's controller: evaluate_baseline and "baseline" scales
  SimulationOptions simulation;     // horizon, substeps, fall limit; Ts comes per scenario
  std::vector<LawKind> laws;        // the study's laws: "baseline" scales computed for each
  ObjectiveSpec objective;          // the study's [objective]
  BackendOptions backend;           // the simulator (not a study key: --backend); every run, the baseline's included
  bool ideal_loop = false;          // true: every scenario without its rig and every controller with the
                                    // exact velocity (the paper's loop), to compare with the rig
};

}  // namespace smctune
