#include "report/run_record.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "report/atomic_file.hpp"
#include "util/seed_mixing.hpp"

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

}  // namespace smctune
