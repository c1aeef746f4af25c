#pragma once
// A study: one declarative TOML file (studies/*.toml) that fully defines a reproducible
// run, read once into typed settings (TOML never leaves src/study/). Core sections:
//
//   [study]        name, description, seed, extends (a base study: study/study_inheritance.hpp,
//                  docs/study-inheritance.md)
//   [plant]        type = "cart_pendulum" | "overhead_crane" | "furuta_pendulum" | a registered type,
//                  and the type's parameters (g, L, m1, m2, ...: docs/parameters.md)
//   [initial]      x1_deg (or x1 in rad), x2, x3, x4
//   [simulation]   Ts, substeps, horizon, u_max, fall_limit, trajectory_every,
//                  observer_window_start
//   [controller]   laws = [...] (or law), zdot, observer, fixed_time, and the gains k, k1,
//                  k2, eps1, eps2, alpha1, alpha2, beta1, beta2, r, r1, lambda1, lambda2,
//                  gamma1, gamma2, p, phi_s, obs_a, obs_b
//   [[disturbance]] type = "constant" | "step" | "sine" | "noise" and its parameters
//
// The other sections are settings structs owned by the modules that use them, each read
// by its own file src/study/<section>_section.cpp, once, in parse_study():
//
//   [scenarios]  ScenarioSetSpec   (scenario/scenario_set_spec.hpp)
//   [objective]  ObjectiveSpec     (evaluate/objective_spec.hpp)
//   [requirements] RequirementsSpec (evaluate/requirements.hpp)
//   [reach]      ReachSettings     (sim/reach_settings.hpp)
//   [fit]        FitSettings       (fit/fit_settings.hpp)
//   [tune]       TuneSettings      (tune/tune_settings.hpp)
//   [pareto]     ParetoSettings    (tune/pareto_settings.hpp)
//   [validate]   ValidateSettings  (tune/validate_settings.hpp)
//
// and the core section [rig] (sim/rig_settings.hpp): sensors, velocity estimator,
// actuator, every key settable with --set.
//
// so a typo in any section refuses the whole file before anything runs. Every scalar
// parameter (docs/parameters.md) can be overridden with `--set name=value`
// (apply_overrides: all applied, then validated once, by the same rules as the file).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "control/reaching_law.hpp"
#include "evaluate/evaluation_inputs.hpp"
#include "evaluate/requirements.hpp"
#include "fit/fit_settings.hpp"
#include "model/plant_params.hpp"
#include "scenario/scenario_set.hpp"
#include "sim/disturbance.hpp"
#include "sim/reach_settings.hpp"
#include "sim/simulation.hpp"
#include "study/study_source_file.hpp"
#include "tune/pareto_settings.hpp"
#include "tune/tune_settings.hpp"
#include "tune/validate_settings.hpp"

namespace smctune {

struct Study {
  std::string name = "study";
  std::string description;
  std::filesystem::path source;  // the file it was read from (empty: built in code)
  std::vector<StudySourceFile> files;  // that file, then every study it extends (in order)
  // Two seeds, so that a search can be repeated on the same problem (docs/study-files.md
  // "Seeds"): `seed` is the problem's, every random draw that defines what is simulated
  // (random scenario axes without their own seed, noise terms and measurement noise
  // streams); `search_seed` is the optimisers' (pagmo, NLopt, the surrogate's gain
  // samples). [study] seed sets both; [scenarios] seed (or --scenario-seed) the first,
  // [tune] seed (or --seed) the second.
  std::uint64_t seed = 1;
  std::uint64_t search_seed = 1;

  PlantParams plant;
  PlantState<double> x0{};                  // rad, rad/s, m, m/s
  SimulationOptions simulation;
  ControllerSpec controller;                // controller.law is ignored: see laws
  std::vector<LawKind> laws = {LawKind::fprl, LawKind::dprl, LawKind::pdprl};
  std::vector<DisturbanceTerm> disturbance;
  bool fixed_time = false;                  // require alpha1 + alpha2 = 2, beta1 + beta2 = 2

  ScenarioSetSpec scenarios;                // [scenarios]; no sets: the base scenario alone
  ObjectiveSpec objective;                  // [objective]; its defaults when absent
  RequirementsSpec requirements;            // [requirements]; none when absent (docs/requirements.md)
  ReachSettings reach;                      // [reach]
  FitSettings fit;                          // [fit]
  std::optional<TuneSettings> tune;         // [tune], when the file has one
  std::optional<ParetoSettings> pareto;     // [pareto], when the file has one
  ValidateSettings validate;                // [validate]; its defaults when absent

  // Where each key of the core sections was written ("section.key" -> "file:line:col"),
  // for the cross-key refusals of validate_study after --set.
  std::map<std::string, std::string> key_locations;
  // "section.key" -> the "--set name=value" that set it last (refusals after --set name it).
  std::map<std::string, std::string> overridden;

  /// The closed-loop spec of one law of this study.
  ClosedLoopSpec closed_loop(LawKind law) const;
  /// The study's own scenario (what every scenario set varies).
  ScenarioBase scenario_base() const;
  /// origin for messages: the file, or "study" when built in code.
  std::string origin() const;
};

/// What an Evaluator of the study's set `scenario_set` (empty: the default) needs.
EvaluationInputs evaluation_inputs(const Study& study, std::string_view scenario_set = {});

/// resolve_scenario_set(study.scenarios, study.scenario_base(), study.seed, name).
ScenarioSet resolve_scenario_set(const Study& study, std::string_view name = {});

/// Names of the sets of the study's [scenarios] (alphabetical).
std::vector<std::string> scenario_set_names(const Study& study);

/// Reads and validates a study file. Throws StudyError (file:line:col, key, rule, value).
Study load_study(const std::filesystem::path& path);

/// Parses a study from text; `origin` names it in error messages.
Study parse_study(std::string_view text, const std::string& origin);

/// Applies every `name=value` override (docs/parameters.md names), in order, each checked
/// by its own key's rule, then validates the study once: coupled gains
/// (k + k1 + k2 = eps1 + eps2) change together. A refusal caused by an override names
/// its `--set name=value` instead of a file line (docs/study-inheritance.md). Throws
/// StudyError.
void apply_overrides(Study& study, const std::vector<std::string>& assignments);

/// apply_overrides with one assignment.
void apply_override(Study& study, std::string_view assignment);

/// Sets both seeds ([study] seed, `--set seed=`): set_scenario_seed and set_search_seed.
void set_study_seed(Study& study, std::uint64_t seed);

/// Sets the problem seed and re-derives every noise stream that comes from it (the
/// [[disturbance]] noise terms without their own `seed`): [scenarios] seed,
/// `--scenario-seed`.
void set_scenario_seed(Study& study, std::uint64_t seed);

/// Sets the optimisers' seed only ([tune] seed, `--seed`): the scenarios, the baseline's
/// numbers and every noise stream stay as they are.
void set_search_seed(Study& study, std::uint64_t seed);

/// Cross-key rules (continuity constraint, fixed-time condition, ...). Throws StudyError.
void validate_study(const Study& study);

/// The names `--set` accepts, in documentation order.
std::vector<std::string> overridable_parameters();

/// The admissible-range rule of the real parameter `name` (a docs/parameters.md name) as it reads
/// in error messages (e.g. "0 < alpha1 < 1") when `value` breaks it; nothing when it
/// holds. The same rules as study files and --set. Throws std::invalid_argument when
/// `name` is not a real parameter.
std::optional<std::string> real_parameter_rule_violation(std::string_view name, double value);

/// Continuity rule of docs/model.md: |k + k1 + k2 - eps1 - eps2| <= tol * max(1, k + k1 + k2).
inline constexpr double continuity_tolerance = 1e-9;

}  // namespace smctune
