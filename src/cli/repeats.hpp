#pragma once
// `--repeats R` of tune and pareto (tune/repeat_summary.hpp): the option, where each
// repeat's folder goes, and the printed summary.
#include <cstdint>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "tune/repeat_summary.hpp"

namespace smctune::cli {

/// --repeats R (1 <= R <= 1000; default 1: no repeats).
void add_repeats_option(CLI::App& command, int& repeats);

/// "repeats/seed-<s>": the folder of the repeat with search seed s, inside the main one.
std::string repeat_folder(std::uint64_t search_seed);

/// The options of repeat r >= 1 of a run whose first repeat used search seed `seed` and
/// wrote `main_dir`: --seed seed + r, --out main_dir/repeat_folder(seed + r), no report
/// (the main folder's covers them), nothing on stdout.
CommonOptions repeat_options(const CommonOptions& common, const std::filesystem::path& main_dir, std::uint64_t seed,
                             int r);

/// After the last repeat: the intervals and comparisons, repeats.json and repeats.csv in
/// `main_dir`, its report again (with the Repeats section; not with --no-report), then on
/// stdout either one JSON document (the first repeat's `first_document` with "repeats")
/// or the table.
void finish_repeats(RepeatSummary& summary, const CommonOptions& common, const std::filesystem::path& main_dir,
                    const nlohmann::json& first_document);

}  // namespace smctune::cli
