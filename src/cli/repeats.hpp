#pragma once
// `--repeats R` of tune and pareto (tune/repeat_summary.hpp): the option, where each
// repeat's folder goes, and the printed summary.
#include <cstdint>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "tune/repeat_summary.hpp"

namespace smctune::cli {

/// --repeats R (1 <= R <= 1000; default 1: no repeats).
void add_repeats_option(CLI::App& command, int& repeats);

/// "repeats/seed-<s>": the folder of the repeat with search seed s, inside the main one.
std::string repeat_folder(std::uint64_t search_seed);

/// The table of repeats.json on stdout.
void print_repeats(const RepeatSummary& summary, const std::filesystem::path& out_dir);

}  // namespace smctune::cli
