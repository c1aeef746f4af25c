#pragma once
// The fields of a Provenance (report/provenance.hpp) as they appear in every
// "provenance" object of the outputs: git_commit, git_dirty, the versions (smctune,
// nlopt, tbb, eigen, tomlplusplus, nlohmann_json, glibc), compiler, threads, mpi_ranks, resumed. A result
// adds its own fields (tune: wall time, replayed evaluations; simulate and evaluate: the
// study files, overrides and seed).
#include <nlohmann/json.hpp>

#include "report/provenance.hpp"

namespace smctune {

nlohmann::json provenance_json(const Provenance& provenance);

}  // namespace smctune
