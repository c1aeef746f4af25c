#pragma once
// Scenario sets of a study's [scenarios] section: the runs an evaluation covers,
// resolved once, up front, with explicit seeds, and written to
// results/<study>/scenarios.csv with an id per scenario.
//
// A set is an array of axes; the set is the Cartesian product of its axes (the first
// axis varies slowest); inside an axis every factor is zipped (equal lengths):
//
//   [scenarios]
//   default = "robust"                       # set used when none is named
//   [scenarios.disturbances]                 # named disturbance profiles
//   none  = []
//   sine  = [{ type = "sine", amplitude = 0.2, omega = 1.0 }]
//   [[scenarios.sets.robust]]                # axis 1: a grid
//   x1_deg = { from = -60.0, to = 60.0, step = 30.0, exclude = [0.0] }
//   [[scenarios.sets.robust]]                # axis 2: a list
//   disturbance = ["none", "sine"]
//   [[scenarios.sets.robust]]                # axis 3: relative uncertainty, +-20 %
//   m1 = { relative = 0.2 }                  # -> m1 (1 - 0.2), m1 (1 + 0.2)
//   [[scenarios.sets.random]]                # a seeded random axis: 32 draws
//   samples = 32
//   seed = 7                                 # optional; default the study's seed
//   x1_deg = { uniform = [-60.0, 60.0] }
//   m1 = { relative = 0.2 }                  # uniform in m1 [0.8, 1.2]
//   disturbance = ["none", "sine"]           # uniform choice
//
// Factors: x1_deg, x1, x2, x3, x4 (initial state; x1 in rad), the plant type's
// parameters by name, e.g. g, L, m1, m2 (plant, absolute), Ts (s), disturbance (a
// profile name, replacing the study's [[disturbance]]), disturbance_scale (multiplies
// every term's amplitude, value and rms), rig (a rig name of [scenarios.rigs], "study"
// for the study's [rig], "ideal" for none).
// Values: a list [a, b, ...]; a grid {from, to, step | count, exclude = [...]} (count
// points linspace, or from, from + step, ... <= to + 1e-9 step); {relative = r,
// points = 2 | odd n} (nominal (1 + r t), t evenly spaced in [-1, 1]; r in [0, 1)). In a
// random axis: {uniform = [lo, hi]}, {relative = r} (uniform in nominal [1 - r, 1 + r])
// or a list (uniform choice). Draws use SplitMix64 from (seed, set name, axis, sample).
// A set without axes, or a study without [scenarios], has the single base scenario:
// the study's [initial], [plant], [simulation] Ts and [[disturbance]].
//
// Noise terms of scenario i draw their sines from the stream (study seed, i, term
// index), so scenarios differ and no stream depends on a thread.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "model/plant_params.hpp"
#include "scenario/scenario_set_spec.hpp"
#include "sim/disturbance.hpp"
#include "sim/simulation.hpp"

namespace smctune {

struct Scenario {
  std::size_t id = 0;
  PlantParams plant;
  PlantState<double> x0{};                    // rad, rad/s, m, m/s
  double Ts = 1e-3;                           // s
  std::string disturbance_name = "study";     // profile name ("study": the [[disturbance]] list)
  double disturbance_scale = 1.0;
  std::vector<DisturbanceTerm> disturbance;   // resolved terms, noise seeds set
  std::string rig_name = "study";             // rig profile ("study": the study's [rig]; "ideal")
  RigSettings rig;                            // resolved
  std::uint64_t measurement_stream = 0;       // measurement-noise stream: (seed, "rig", id)
};

struct ScenarioSet {
  std::string name;                           // "base" when the study has no sets
  std::vector<std::string> factors;           // the factors the set varies, in axis order
  std::vector<Scenario> scenarios;            // scenarios[i].id == i
};

/// The study's own scenario, which every set varies: the base plant, x0, Ts and
/// [[disturbance]] terms (noise seeds as the study derived them), and the horizon every
/// scenario's Ts must fit in.
struct ScenarioBase {
  PlantParams plant;
  PlantState<double> x0{};                    // rad, rad/s, m, m/s
  double Ts = 1e-3;                           // s
  double horizon = 10.0;                      // s
  std::vector<DisturbanceTerm> disturbance;
  RigSettings rig;                            // the study's [rig]
};

/// The set `name` of `spec` (empty: spec.default_name, else the only set, else "base")
/// around `base`; `seed` is the study's seed (random axes without their own, noise
/// streams). Throws StudyError (file:line:col, key, rule, value) for an unknown name or
/// a scenario whose Ts exceeds the horizon.
ScenarioSet resolve_scenario_set(const ScenarioSetSpec& spec, const ScenarioBase& base, std::uint64_t seed,
                                 std::string_view name = {});

/// Names of the sets `spec` defines (alphabetical: TOML tables are unordered).
std::vector<std::string> scenario_set_names(const ScenarioSetSpec& spec);

/// The closed-loop run of `scenario` on top of `base`: the scenario's true plant, x0,
/// Ts and disturbance replace base's; controller, model (the nominal plant the
/// controller assumes, when set), horizon and the other options stay base's.
ClosedLoopSpec scenario_closed_loop(ClosedLoopSpec base, const Scenario& scenario);

/// One row per scenario: id, x1_deg, x1, x2, x3, x4, g, L, m1, m2, Ts, disturbance,
/// disturbance_scale, rig (17 significant digits; x1_deg, derived from x1, with 15).
std::string scenarios_csv(const ScenarioSet& set);
}  // namespace smctune
