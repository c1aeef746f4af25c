#include "report/run_record.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "report/atomic_file.hpp"
#include "util/bounded_file.hpp"
#include "util/seed_mixing.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

// Where each study file goes under study/: its path relative to the study's directory,
// with "_" for every ".." the deepest base needs.
std::vector<std::filesystem::path> copy_layout(const std::vector<StudySourceFile>& files) {
  std::vector<std::filesystem::path> relative;
  const std::filesystem::path root = std::filesystem::absolute(files.front().path).lexically_normal().parent_path();
  std::size_t depth = 0;
  for (const auto& f : files) {
    std::filesystem::path rel = std::filesystem::absolute(f.path).lexically_normal().lexically_relative(root);
    if (rel.empty()) rel = f.path.filename();
    std::size_t up = 0;
    for (const auto& part : rel) {
      if (part == "..") ++up;
      else break;
    }
    depth = std::max(depth, up);
    relative.push_back(rel);
  }
  std::filesystem::path prefix;
  for (std::size_t i = 0; i < depth; ++i) prefix /= "_";
  std::vector<std::filesystem::path> out;
  for (const auto& rel : relative) out.push_back((std::filesystem::path("study") / prefix / rel).lexically_normal());
  return out;
}

}  // namespace

std::string fnv1a64_hex(std::string_view bytes) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  return hash;
}

void write_run_record(const std::filesystem::path& dir, const Study& study, const RunRecord& record) {
  nlohmann::json files = nlohmann::json::array();
  std::filesystem::path main_copy;
  if (!study.files.empty()) {
    const auto layout = copy_layout(study.files);
    for (std::size_t i = 0; i < study.files.size(); ++i) {
      const StudySourceFile& f = study.files[i];
      write_file_atomic(dir / layout[i], f.bytes);
      files.push_back({{"path", f.path.string()},
                       {"copy", layout[i].generic_string()},
                       {"bytes", f.bytes.size()},
                       {"fnv1a64", fnv1a64_hex(f.bytes)}});
    }
    main_copy = layout.front();
  }
  // "seed" is the search seed; "scenario_seed" (the problem's) only when it differs, so
  // that the record of a one-seed study keeps its bytes.
  nlohmann::json doc = {{"verb", record.verb},
                        {"study_name", study.name},
                        {"study", main_copy.generic_string()},
                        {"study_files", files},
                        {"overrides", record.overrides},
                        {"seed", study.search_seed},
                        {"options", record.options},
                        {"provenance", record.provenance}};
  if (study.seed != study.search_seed) doc["scenario_seed"] = study.seed;
  write_file_atomic(dir / "run.json", doc.dump(2) + "\n");
}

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

LoadedRun load_run_record(const std::filesystem::path& dir) {
  const std::filesystem::path run_file = dir / "run.json";
  LoadedRun run;
  run.record = read_run_json(run_file);
  const auto corrupt = [&](const std::string& what) { throw StudyError(run_file.string() + ": " + what); };
  const nlohmann::json& r = run.record;
  if (!r.is_object() || !r.contains("study") || !r["study"].is_string() || !r.contains("study_files") ||
      !r["study_files"].is_array() || r["study_files"].empty() || !r.contains("overrides") ||
      !r["overrides"].is_array() || !r.contains("seed") || !r["seed"].is_number_unsigned() || !r.contains("verb"))
    corrupt("not a run record (needs verb, study, study_files, overrides, seed)");
  for (const auto& f : r["study_files"]) {
    if (!f.contains("copy") || !f["copy"].is_string() || !f.contains("fnv1a64") || !f.contains("bytes") || !f.contains("path"))
      corrupt("study_files entry without copy, path, bytes, fnv1a64");
    const std::filesystem::path copy = dir / f["copy"].get<std::string>();
    const std::string bytes = read_run_text(copy);
    if (bytes.size() != f["bytes"].get<std::size_t>() || fnv1a64_hex(bytes) != f["fnv1a64"].get<std::string>())
      throw StudyError(copy.string() + ": corrupt (its size or FNV-1a 64 hash differs from run.json's " +
                       f["fnv1a64"].get<std::string>() + ")");
    run.files.push_back({f["path"].get<std::string>(), bytes});
  }
  std::vector<std::string> overrides;
  for (const auto& o : r["overrides"]) overrides.push_back(o.get<std::string>());
  run.study = load_study(dir / r["study"].get<std::string>());
  if (r.contains("study_name") && r["study_name"].is_string()) run.study.name = r["study_name"].get<std::string>();
  apply_overrides(run.study, overrides);
  set_study_seed(run.study, r["seed"].get<std::uint64_t>());
  if (r.contains("scenario_seed")) {
    if (!r["scenario_seed"].is_number_unsigned()) corrupt("scenario_seed is not an unsigned integer");
    set_scenario_seed(run.study, r["scenario_seed"].get<std::uint64_t>());
  }
  return run;
}

}  // namespace smctune
