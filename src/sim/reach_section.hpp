#pragma once
// The [reach] section of a study file: the 1-D reaching-time cases of `smctune reach`
// (the paper's Fig. 4: s' = -R(s) from s0 = 1, 5, 50 for each of the study's laws).
//
//   [reach]
//   s0 = [1.0, 5.0, 50.0]   # initial sliding variables (finite; sign irrelevant, R odd)
//   eta = 1e-3              # rk4 step / local time scale |s|/R(|s|), in (0, 0.1]
//   h_max = 1e-2            # largest rk4 step [s], > 0
//   threshold = 1e-12       # stop once |s| < threshold, > 0
//
// Failure behaviour: an unknown key, a wrong type or a value outside its rule throws
// StudyError "file:line:col: key 'reach.eta': rule 0 < eta <= 0.1, got 2".
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "sim/reaching_time.hpp"

namespace smctune {

struct ReachSection {
  std::vector<double> s0 = {1.0, 5.0, 50.0};
  ReachingSimulationOptions simulation;
};

/// Typed view of [reach]; nullptr gives the defaults. Throws StudyError.
ReachSection parse_reach_section(const toml::table* section, const std::string& origin);

/// The study-section hook (study/study_sections.cpp): parses and discards.
void validate_reach_section(const toml::table& section, const std::string& origin);

}  // namespace smctune
