#include "cli/run_provenance.hpp"

#include <cstdio>

#include "cli/provenance.hpp"
#include "report/provenance_json.hpp"
#include "util/seed_mixing.hpp"

namespace smctune::cli {

nlohmann::json run_provenance(const CommonOptions& options, const Study& study) {
  nlohmann::json files = nlohmann::json::array();
  for (const StudySourceFile& f : study.files) {
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a64(f.bytes)));
    files.push_back({{"path", f.path.string()}, {"bytes", f.bytes.size()}, {"fnv1a64", hash}});
  }
  nlohmann::json provenance = provenance_json(gather_provenance(options.threads, false, study));
  provenance.erase("resumed");  // simulate and evaluate never resume
  provenance["study_files"] = files;
  provenance["overrides"] = options.overrides;
  // simulate and evaluate search nothing: their numbers follow the problem seed alone.
  provenance["seed"] = study.seed;                       // the problem seed ([scenarios] seed)
  provenance["scenario_seed_option"] = options.scenario_seed_given;
  provenance["seed_option"] = options.seed_given;
  provenance["rig"] = rig_json(study.simulation.rig, study.controller.velocity);
  return provenance;
}

}  // namespace smctune::cli
