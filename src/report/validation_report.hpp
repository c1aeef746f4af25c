#pragma once
// The outputs of `smctune validate` (docs/validate.md): validate.json (the box, and per
// requirement and gain set the worst case found, its coordinates, value, margin, the
// evaluations it took, the Monte Carlo probability of violation with its 95 % interval)
// and the Markdown section "Worst cases" that the run report shows. Formats a
// ValidationResult handed to it; computes nothing.
#include <string>

#include <nlohmann/json.hpp>

#include "tune/validation_study.hpp"

namespace smctune {

nlohmann::json validation_json(const ValidationResult& result);

/// The report section, from validate.json's document (so `smctune report` can render it
/// from a run folder).
std::string validation_markdown(const nlohmann::json& validate);

/// The one-line verdict `smctune validate` prints per requirement and the summary.
std::string validation_summary_text(const ValidationResult& result);

}  // namespace smctune
