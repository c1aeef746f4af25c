#pragma once
// run.json and study/: what `smctune report DIR` needs to rebuild a run's report from its
// folder alone (docs/reports.md). Written by tune, pareto, fit and evaluate at the end:
//
//   DIR/study/...   the study file and every base it extends, byte for byte, laid out
//                   as they were relative to the study (so `extends` still resolves);
//                   "_/" levels stand in for ".." when a base lies above the study
//   DIR/run.json    {"verb", "study" (the copy, relative to DIR), "study_files": [{"path"
//                   (as given on the command line or resolved by extends), "copy",
//                   "bytes", "fnv1a64"}], "overrides" [--set, in order], "seed",
//                   "options" (the verb's own: scenario set, laws), "provenance"
//                   {command line, host, commit, versions, threads, ...}}
//
// Everything outside "provenance" is the same bytes for the same study and seed.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/study.hpp"

namespace smctune {

struct RunRecord {
  std::string verb;                      // tune, pareto, fit, evaluate
  std::vector<std::string> overrides;    // --set name=value, in order
  nlohmann::json options = nlohmann::json::object();
  nlohmann::json provenance = nlohmann::json::object();
};

/// FNV-1a 64 of `bytes` as 16 hex digits (the hash provenance objects print).
std::string fnv1a64_hex(std::string_view bytes);

/// Copies study.files into dir/study/ and writes dir/run.json (atomically).
void write_run_record(const std::filesystem::path& dir, const Study& study, const RunRecord& record);

/// A run folder's record, read back and checked.
struct LoadedRun {
  nlohmann::json record;                 // run.json
  Study study;                           // the copied study with the overrides and seed applied
  std::vector<StudySourceFile> files;    // the copies as read (original path, bytes)
};

/// Reads dir/run.json and dir/study/..., checks each copy against its size and hash, and
/// rebuilds the study. Throws StudyError naming the file that is missing or corrupt.
LoadedRun load_run_record(const std::filesystem::path& dir);

/// Deepest JSON a run folder's files may nest (objects and arrays; the verbs write 7 at
/// most): the report walks documents recursively.
inline constexpr std::size_t max_run_json_depth = 64;

/// Reads a JSON file of a run folder. Throws StudyError "<file>: missing", "<file>: rule
/// JSON nested at most 64 deep, got deeper" or "<file>: not valid JSON (...)".
nlohmann::json read_run_json(const std::filesystem::path& file);

/// The same on a file's text; `file` names it in refusals.
nlohmann::json parse_run_json(std::string_view text, const std::filesystem::path& file);

/// Largest file of a run folder `smctune report` reads: 1 GiB.
inline constexpr std::size_t max_run_file_bytes = std::size_t{1} << 30;

/// Reads a text file of a run folder, a regular file of at most max_run_file_bytes
/// (util/bounded_file.hpp). Throws StudyError "<file>: missing" or "<file>: rule <rule>,
/// got <what>" (a directory or device in its place, too large, a read error).
std::string read_run_text(const std::filesystem::path& file);

}  // namespace smctune
