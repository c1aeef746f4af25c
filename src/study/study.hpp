#pragma once
// A study: one declarative TOML file (studies/*.toml) that fully defines a reproducible
// run (DESIGN.md "Data flow"). Sections handled here:
//
//   [study]        name, description, seed, extends (a base study: study/study_inheritance.hpp)
//   [plant]        type = "cart_pendulum" | "overhead_crane", g, L, m1, m2
//   [initial]      x1_deg (or x1 in rad), x2, x3, x4
//   [simulation]   Ts, substeps, horizon, u_max, fall_limit, trajectory_every,
//                  observer_window_start
//   [controller]   laws = [...] (or law), zdot, observer, fixed_time, and the gains k, k1,
//                  k2, eps1, eps2, alpha1, alpha2, beta1, beta2, r, r1, lambda1, lambda2,
//                  gamma1, gamma2, p, phi_s, obs_a, obs_b
//   [[disturbance]] type = "constant" | "step" | "sine" | "noise" and its parameters
//
// Other sections ([reach], [fit], [scenarios], [objective], [tune], ...) belong to the
// modules that use them; their parsers are called from load_study() so that a typo in
// any section refuses the whole file before anything runs. Every scalar parameter can be
// overridden with `--set name=value` (apply_overrides: all applied, then validated
// once, by the same rules as the file).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "control/reaching_law.hpp"
#include "model/plant_model.hpp"
#include "sim/disturbance.hpp"
#include "sim/simulation.hpp"
#include "study/study_inheritance.hpp"

namespace smctune {

struct Study {
  std::string name = "study";
  std::string description;
  std::filesystem::path source;  // the file it was read from (empty: built in code)
  std::vector<StudySourceFile> files;  // that file, then every study it extends (in order)
  std::uint64_t seed = 1;

  PlantParams plant;
  PlantState<double> x0{};                  // rad, rad/s, m, m/s
  SimulationOptions simulation;
  ControllerSpec controller;                // controller.law is ignored: see laws
  std::vector<LawKind> laws = {LawKind::fprl, LawKind::dprl, LawKind::pdprl};
  std::vector<DisturbanceTerm> disturbance;
  bool fixed_time = false;                  // require alpha1 + alpha2 = 2, beta1 + beta2 = 2

  std::map<std::string, std::string> overridden;  // "section.key" -> the "--set name=value"
                                                  // that set it last (refusals name it)

  toml::table document;                     // the parsed file merged over its bases, for the
                                            // modules' sections

  /// The closed-loop spec of one law of this study.
  ClosedLoopSpec closed_loop(LawKind law) const;
};

/// Reads and validates a study file. Throws StudyError (file:line:col, key, rule, value).
Study load_study(const std::filesystem::path& path);

/// Parses a study from text; `origin` names it in error messages.
Study parse_study(std::string_view text, const std::string& origin);

/// Applies every `name=value` override (parameter names of docs/study-inheritance.md), in
/// order, each checked by its own key's rule, then validates the study once: coupled
/// gains (k + k1 + k2 = eps1 + eps2) change together. A refusal caused by an override
/// names its `--set name=value` instead of a file line. Throws StudyError.
void apply_overrides(Study& study, const std::vector<std::string>& assignments);

/// apply_overrides with one assignment.
void apply_override(Study& study, std::string_view assignment);

/// Sets the study seed and re-derives every noise stream that comes from it (the
/// [[disturbance]] noise terms without their own `seed`): what `--seed` and
/// `--set seed=` do.
void set_study_seed(Study& study, std::uint64_t seed);

/// Cross-key rules (continuity constraint, fixed-time condition, ...). Throws StudyError.
void validate_study(const Study& study);

/// The names `--set` accepts, in documentation order.
std::vector<std::string> overridable_parameters();

/// The admissible-range rule of the real parameter `name` (a DESIGN.md name) as it reads
/// in error messages (e.g. "0 < alpha1 < 1") when `value` breaks it; nothing when it
/// holds. The same rules as study files and --set. Throws std::invalid_argument when
/// `name` is not a real parameter.
std::optional<std::string> real_parameter_rule_violation(std::string_view name, double value);

/// Continuity rule of DESIGN.md: |k + k1 + k2 - eps1 - eps2| <= tol * max(1, k + k1 + k2).
inline constexpr double continuity_tolerance = 1e-9;

}  // namespace smctune
