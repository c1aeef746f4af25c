#include "report/provenance_json.hpp"

namespace smctune {

nlohmann::json provenance_json(const Provenance& p) {
  return {{"resumed", p.resumed},
          {"threads", p.threads},
          {"mpi_ranks", p.ranks},
          {"backend", p.backend},
          {"batch_width", p.batch_width},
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

}  // namespace smctune
