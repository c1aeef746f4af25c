#include "cli/provenance.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <unistd.h>
#if defined(__GLIBC__)
#include <gnu/libc-version.h>
#endif

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <tbb/version.h>

#include "evaluate/rank_distribution.hpp"
#include "sim/batch_simulation.hpp"
#include "smctune_git_revision.hpp"  // generated at build time (cmake/git_revision.cmake)
#include "study/study_problems.hpp"
#include "util/seed_mixing.hpp"

namespace smctune::cli {
namespace {

std::vector<std::string>& remembered_arguments() {
  static std::vector<std::string> arguments;
  return arguments;
}

}  // namespace

void remember_command_line(int argc, char** argv) {
  remembered_arguments().assign(argv, argv + argc);
}

std::string command_line() {
  std::string line;
  for (const std::string& a : remembered_arguments()) {
    const bool plain = !a.empty() && a.find_first_of(" \t\n'\"\\$`*?[]{}()<>|;&#~") == std::string::npos;
    std::string word = plain ? a : std::string("'");
    if (!plain) {
      for (char c : a) word += c == '\'' ? std::string("'\\''") : std::string(1, c);
      word += '\'';
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return line;
}

Provenance gather_provenance(int threads, bool resumed, const Study& study) {
  Provenance p;
  p.search_seed = study.search_seed;
  p.scenario_seed = study.seed;
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  p.git_commit = SMCTUNE_GIT_COMMIT;
  p.git_dirty = SMCTUNE_GIT_DIRTY;
  p.smctune = SMCTUNE_VERSION;
  p.nlopt = std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix);
  p.tbb = std::to_string(TBB_VERSION_MAJOR) + "." + std::to_string(TBB_VERSION_MINOR);
  p.eigen = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
            std::to_string(EIGEN_MINOR_VERSION);
  p.tomlplusplus = toml_library_version();
  p.nlohmann_json = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) +
                    "." + std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  // The C library at run time: libm's bits are the scalar path's, libmvec's the batch
  // path's (docs/batch-backend.md), so a result regenerates bit for bit with the same one.
#if defined(__GLIBC__)
  p.glibc = gnu_get_libc_version();
#else
  p.glibc = "none";
#endif
  p.compiler = __VERSION__;
  p.threads = threads;
  p.ranks = rank_count();
  p.resumed = resumed;
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) == 0) p.host = host;
  return p;
}

nlohmann::json provenance_json(const Provenance& p) {
  return {{"resumed", p.resumed},
          {"threads", p.threads},
          {"mpi_ranks", p.ranks},
          {"backend", p.backend},
          {"batch_width", p.batch_width},
          {"search_seed", p.search_seed},
          {"scenario_seed", p.scenario_seed},
          {"git_commit", p.git_commit},
          {"git_dirty", p.git_dirty},
          {"smctune", p.smctune},
          {"nlopt", p.nlopt},
          {"tbb", p.tbb},
          {"eigen", p.eigen},
          {"tomlplusplus", p.tomlplusplus},
          {"nlohmann_json", p.nlohmann_json},
          {"glibc", p.glibc},
          {"compiler", p.compiler},
          {"host", p.host}};
}

nlohmann::json rig_json(const RigSettings& rig, const VelocityEstimatorSettings& velocity) {
  if (rig.ideal() && velocity.kind == VelocityEstimate::exact) return "ideal";
  const MeasurementSettings& m = rig.measurement;
  const ActuationSettings& a = rig.actuation;
  nlohmann::json j = {{"x1_resolution", m.x1.resolution},
                      {"x1_noise_std", m.x1.noise_std},
                      {"x1_bias", m.x1.bias},
                      {"x3_resolution", m.x3.resolution},
                      {"x3_noise_std", m.x3.noise_std},
                      {"x3_bias", m.x3.bias},
                      {"delay_samples", m.delay_samples},
                      {"velocity", to_string(velocity.kind)},
                      {"velocity_tau", velocity.tau},
                      {"levant_lambda0", velocity.levant_lambda0},
                      {"levant_lambda1", velocity.levant_lambda1},
                      {"levant_L1", velocity.levant_L1},
                      {"levant_L3", velocity.levant_L3},
                      {"computation_delay", a.computation_delay},
                      {"dead_zone", a.dead_zone},
                      {"lag_tau", a.lag_tau},
                      {"viscous_friction", a.viscous_friction},
                      {"coulomb_friction", a.coulomb_friction},
                      {"static_friction", a.static_friction},
                      {"stick_velocity", a.stick_velocity}};
  j["rate_limit"] = std::isfinite(a.rate_limit) ? nlohmann::json(a.rate_limit) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json tune_provenance_json(const Provenance& provenance, const TuneSummary& summary) {
  nlohmann::json j = provenance_json(provenance);
  j["wall_time_s"] = summary.wall_time;
  j["replayed_evaluations"] = summary.replayed;
  return j;
}

nlohmann::json simulator_json(const Evaluator& evaluator) {
  return {{"backend", std::string(to_string(evaluator.backend()))}, {"batch_width", evaluator.batch_width()}};
}

nlohmann::json run_provenance(const CommonOptions& options, const Study& study, const nlohmann::json& extra) {
  nlohmann::json files = nlohmann::json::array();
  for (const StudySourceFile& f : study.files)
    files.push_back({{"path", f.path.string()}, {"bytes", f.bytes.size()}, {"fnv1a64", fnv1a64_hex(f.bytes)}});
  nlohmann::json provenance = provenance_json(gather_provenance(options.threads, false, study));
  provenance.erase("resumed");  // simulate and evaluate never resume
  provenance["study_files"] = files;
  provenance["overrides"] = options.overrides;
  // simulate and evaluate search nothing: their numbers follow the problem seed alone.
  provenance["seed"] = study.seed;                       // the problem seed ([scenarios] seed)
  provenance["scenario_seed_option"] = options.scenario_seed_given;
  provenance["seed_option"] = options.seed_given;
  provenance["rig"] = rig_json(study.simulation.rig, study.controller.velocity);
  provenance.update(extra);
  return provenance;
}


nlohmann::json run_record_provenance(const CommonOptions& options, const Study& study, const nlohmann::json& simulator,
                                     double wall_time_s) {
  nlohmann::json provenance = provenance_json(gather_provenance(options.threads, false, study));
  provenance.erase("resumed");
  provenance.erase("backend");
  provenance.erase("batch_width");
  if (simulator.is_object())
    for (const auto& [key, value] : simulator.items()) provenance[key] = value;
  provenance["command_line"] = command_line();
  provenance["rig"] = rig_json(study.simulation.rig, study.controller.velocity);
  provenance["wall_time_s"] = wall_time_s;
  return provenance;
}

}  // namespace smctune::cli
