#include "cli/run_provenance.hpp"

#include <cstdio>

#include <cstdint>
#include <string_view>

#include "tune/tune_study.hpp"

namespace smctune::cli {
namespace {

// 64-bit FNV-1a with the standard offset basis and prime (the --resume fingerprint of
// tune/evaluation_log.hpp uses another basis and is not a file identity).
std::uint64_t fnv1a64_of(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace

nlohmann::json run_provenance(const CommonOptions& options, const Study& study) {
  nlohmann::json files = nlohmann::json::array();
  for (const StudySourceFile& f : study.files) {
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a64_of(f.bytes)));
    files.push_back({{"path", f.path.string()}, {"bytes", f.bytes.size()}, {"fnv1a64", hash}});
  }
  nlohmann::json provenance = software_provenance();
  provenance["study_files"] = files;
  provenance["overrides"] = options.overrides;
  provenance["seed"] = study.seed;
  provenance["seed_option"] = options.seed_given;
  provenance["threads"] = options.threads;
  return provenance;
}

}  // namespace smctune::cli
