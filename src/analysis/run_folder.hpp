#pragma once
// A run folder read back: run.json and the copied study (written by report/run_record.hpp
// at the end of tune, pareto, fit and evaluate; the layout is documented there), each copy
// checked against its size and hash, and the study rebuilt with the run's overrides and
// seeds. What `smctune report DIR`, `validate DIR` and `export DIR` start from.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/study.hpp"

namespace smctune {

/// A run folder's record, read back and checked.
struct LoadedRun {
  nlohmann::json record;                 // run.json
  Study study;                           // the copied study with the overrides and seed applied
  std::vector<StudySourceFile> files;    // the copies as read (original path, bytes)
};

/// Reads dir/run.json and dir/study/..., checks each copy against its size and hash, and
/// rebuilds the study. Throws StudyError naming the file that is missing or corrupt.
LoadedRun load_run_record(const std::filesystem::path& dir);

}  // namespace smctune
