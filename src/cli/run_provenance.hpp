#pragma once
// The "provenance" object of simulate.json and evaluate.json (docs/study-inheritance.md
// "Provenance"): what was run — the study's files (the study and every base it
// extends: path, size, FNV-1a 64 of the bytes as read), every --set in order, the seed,
// --threads — and with what (git commit, versions: the same fields as tune's
// provenance). Kept apart so that everything outside it is byte-identical between runs.
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"

namespace smctune::cli {

nlohmann::json run_provenance(const CommonOptions& options, const Study& study);

}  // namespace smctune::cli
