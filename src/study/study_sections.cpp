#include "study/study_sections.hpp"

#include <array>

#include "fit/fit_section.hpp"
#include "evaluate/objective_section.hpp"
#include "scenario/scenario_set.hpp"
#include "sim/reach_section.hpp"
#include "study/requirements_section.hpp"
#include "tune/pareto_sweep.hpp"
#include "tune/tune_settings.hpp"

namespace smctune {

// Section validators, one line per module (alphabetical).
static constexpr std::array<StudySectionParser, 7> kSections = {{
    {"fit", &validate_fit_section},
    {"objective", &validate_objective_section},
    {"pareto", &validate_pareto_section},
    {"reach", &validate_reach_section},
    {"requirements", &validate_requirements_section},
    {"scenarios", &validate_scenarios_section},
    {"tune", &validate_tune_section},
}};

std::span<const StudySectionParser> study_sections() { return kSections; }

const StudySectionParser* find_study_section(std::string_view name) {
  for (const auto& s : kSections)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace smctune
