#pragma once
// The TOML readers of the study sections, one file each (src/study/<section>_section.cpp),
// called once by parse_study(). Each turns its table into the module's settings struct,
// refusing a bad key, type or value with StudyError "file:line:col: key 'section.key':
// rule ..., got ..."; the rules themselves are the struct's Validate() where it has one.
// Internal to study/: nothing outside it sees TOML.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "evaluate/objective_spec.hpp"
#include "evaluate/requirements.hpp"
#include "fit/fit_settings.hpp"
#include "scenario/scenario_set_spec.hpp"
#include "sim/disturbance.hpp"
#include "sim/reach_settings.hpp"
#include "tune/pareto_settings.hpp"
#include "tune/tune_settings.hpp"
#include "tune/validate_settings.hpp"

namespace smctune {

/// One disturbance term ({type = ..., ...}) named `path` in messages; a noise term
/// without `seed` has seed_from_study set (the caller derives its stream).
DisturbanceTerm parse_disturbance_term(const toml::node& node, const std::string& origin, const std::string& path);
/// The study's [[disturbance]] array.
std::vector<DisturbanceTerm> parse_disturbance_list(const toml::node& node, const std::string& origin);

FitSettings parse_fit_section(const toml::table& section, const std::string& origin);
ObjectiveSpec parse_objective_section(const toml::table& section, const std::string& origin);
ParetoSettings parse_pareto_section(const toml::table& section, const std::string& origin);
RequirementsSpec parse_requirements_section(const toml::table& section, const std::string& origin);
ReachSettings parse_reach_section(const toml::table& section, const std::string& origin);
ScenarioSetSpec parse_scenarios_section(const toml::table& section, const std::string& origin);
/// A named rig of [scenarios.rigs]: the sensor and actuator keys of [rig] (the same rules),
/// starting from the ideal rig; the velocity estimator keys are the controller's and are
/// refused here (they go in [rig]).
RigSettings parse_rig_profile(const toml::table& table, const std::string& origin, const std::string& path);
TuneSettings parse_tune_section(const toml::table& section, const std::string& origin);
ValidateSettings parse_validate_section(const toml::table& section, const std::string& origin);

}  // namespace smctune
