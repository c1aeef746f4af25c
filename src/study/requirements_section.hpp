#pragma once
// TOML -> RequirementsSpec for a study's [requirements] table (src/evaluate/
// requirements.hpp; every key in docs/requirements.md):
//
//   [requirements]
//   settling_time_x3  = { aggregate = "max", max = 8.0 }             # absolute (s)
//   max_abs_u         = { aggregate = "max", max = "baseline" }      # no worse than the study's gains
//   chattering_energy = { aggregate = "mean", max = { baseline = 0.5 } }   # half of theirs
//   final_abs_x3      = { aggregate = "percentile", q = 90, max = 0.05, min = 0.0 }
//   peak_abs_x3       = [{ aggregate = "max", max = 1.0 }, { max = 0.5 }]   # several on one objective
//
// Keys: aggregate (mean | max | percentile | cvar, default mean), q (percentile, default
// 90), alpha (cvar, default 0.9), max, min (at least one). A refusal names
// file:line:column, the key, the rule and the value (StudyError), before anything runs.
#include <string>

#include <toml++/toml.h>

#include "evaluate/requirements.hpp"

namespace smctune {

struct Study;

/// Parses and validates a [requirements] table (StudyError on bad input).
RequirementsSpec parse_requirements_section(const toml::table& section, const std::string& origin);

/// The study's [requirements] (empty when absent).
RequirementsSpec requirements_section(const Study& study);

/// Section validator for study_sections.cpp.
void validate_requirements_section(const toml::table& section, const std::string& origin);

}  // namespace smctune
