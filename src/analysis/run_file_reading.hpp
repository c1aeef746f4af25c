#pragma once
// Reading the files of a run folder (results/<study>/: run.json, tuned.json, history.csv,
// ...) with the bounds every reader of such a folder obeys: a regular file of at most
// 1 GiB, JSON nested at most 64 deep. Refusals are StudyError naming the file and the
// rule (exit 2), thrown before any output exists.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace smctune {

/// Deepest JSON a run folder's files may nest (objects and arrays; the verbs write 7 at
/// most): the report walks documents recursively.
inline constexpr std::size_t max_run_json_depth = 64;

/// Largest file of a run folder `smctune report` reads: 1 GiB.
inline constexpr std::size_t max_run_file_bytes = std::size_t{1} << 30;

/// Reads a JSON file of a run folder. Throws StudyError "<file>: missing", "<file>: rule
/// JSON nested at most 64 deep, got deeper" or "<file>: not valid JSON (...)".
nlohmann::json read_run_json(const std::filesystem::path& file);

/// The same on a file's text; `file` names it in refusals.
nlohmann::json parse_run_json(std::string_view text, const std::filesystem::path& file);

/// Reads a text file of a run folder, a regular file of at most max_run_file_bytes
/// (util/bounded_file.hpp). Throws StudyError "<file>: missing" or "<file>: rule <rule>,
/// got <what>" (a directory or device in its place, too large, a read error).
std::string read_run_text(const std::filesystem::path& file);

/// json[key] when present, else StudyError "<file>: corrupt: no '<key>'".
const nlohmann::json& required_field(const nlohmann::json& json, const std::string& key, const std::filesystem::path& file);

}  // namespace smctune
