#include "analysis/run_file_reading.hpp"

#include "util/bounded_file.hpp"
#include "util/study_error.hpp"

namespace smctune {

std::string read_run_text(const std::filesystem::path& file) {
  try {
    return read_regular_file(file, max_run_file_bytes);
  } catch (const FileReadError& e) {
    if (e.kind() == FileReadError::Kind::cannot_open)
      throw StudyError(file.string() + ": missing (a run folder of tune, pareto, fit or evaluate has it): " + e.found());
    // A directory or device in its place, a file over the limit, a read error: refused.
    throw StudyError(file.string() + ": rule " + e.rule() + ", got " + e.found());
  }
}

nlohmann::json parse_run_json(std::string_view text, const std::filesystem::path& file) {
  // The parser reports the depth of every value it reads; deeper than the limit is
  // refused there, before a deep document exists (the report walks documents
  // recursively).
  const nlohmann::json::parser_callback_t bounded = [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > static_cast<int>(max_run_json_depth))
      throw StudyError(file.string() + ": rule JSON nested at most " + std::to_string(max_run_json_depth) +
                       " deep, got deeper");
    return true;
  };
  try {
    return nlohmann::json::parse(text, bounded);
  } catch (const nlohmann::json::exception& e) {
    throw StudyError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

nlohmann::json read_run_json(const std::filesystem::path& file) { return parse_run_json(read_run_text(file), file); }

const nlohmann::json& required_field(const nlohmann::json& j, const std::string& key, const std::filesystem::path& file) {
  if (!j.is_object() || !j.contains(key)) throw StudyError(file.string() + ": corrupt: no '" + key + "'");
  return j[key];
}

}  // namespace smctune
