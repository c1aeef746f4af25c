#pragma once
// run.json and study/: what `smctune report DIR` needs to rebuild a run's report from its
// folder alone (docs/reports.md), read back by analysis/run_folder.hpp. Written by tune,
// pareto, fit and evaluate at the end:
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

/// Copies study.files into dir/study/ and writes dir/run.json (atomically).
void write_run_record(const std::filesystem::path& dir, const Study& study, const RunRecord& record);

}  // namespace smctune
