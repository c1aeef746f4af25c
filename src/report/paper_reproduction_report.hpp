#pragma once
// The reproduction of the paper (analysis/paper_reproduction.hpp) written out: report.md
// (the claims first, then Fig. 4, Sections 3.2.1 and 3.2.2, the chattering explanation,
// the identification, the tuned comparison), reproduce.json (the same numbers), the
// figures' CSV data and gnuplot scripts with their PNG and SVG (results/reproduce/).
// Deterministic: no timestamps; the same reproduction gives the same bytes.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "analysis/paper_reproduction.hpp"

namespace smctune {

/// Writes the reproduction into out_dir and returns its numbers (reproduce.json).
nlohmann::json write_paper_reproduction(const PaperReproduction& reproduction, const std::filesystem::path& out_dir);

}  // namespace smctune
