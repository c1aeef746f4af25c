#include "cli/provenance.hpp"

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
#include "smctune_git_revision.hpp"  // generated at build time (cmake/git_revision.cmake)
#include "study/study_problems.hpp"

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

}  // namespace smctune::cli
