#pragma once
// The outputs of `--repeats R` (tune/repeat_summary.hpp), written into the main run
// folder beside the first repeat's own results:
//   repeats.json   measure, direction, the problem seed, each series (group, method,
//                  every repeat's search seed, folder, status and value; mean, standard
//                  deviation, 95 % interval) and every pairwise comparison in a group
//   repeats.csv    one row per repeat: group, method, search_seed, folder, status, value
// and the report's "Repeats" section, rendered from repeats.json (so `smctune report DIR`
// renders it again without re-running anything).
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tune/repeat_summary.hpp"

namespace smctune {

nlohmann::json repeats_json(const RepeatSummary& summary);

/// repeats.json and repeats.csv, each written atomically.
void write_repeats(const std::filesystem::path& directory, const RepeatSummary& summary);

/// The markdown section of a repeats.json document (throws StudyError naming `file` when a
/// field is missing).
std::string repeats_section(const nlohmann::json& repeats, const std::filesystem::path& file);

}  // namespace smctune
