#include "analysis/run_folder.hpp"

#include <cstdint>

#include "analysis/run_file_reading.hpp"
#include "util/seed_mixing.hpp"
#include "util/study_error.hpp"

namespace smctune {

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
