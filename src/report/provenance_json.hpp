#pragma once
// The fields of a Provenance (report/provenance.hpp) as they appear in every
// "provenance" object of the outputs: git_commit, git_dirty, the versions (smctune,
// nlopt, tbb, eigen, tomlplusplus, nlohmann_json, glibc), compiler, threads, mpi_ranks, resumed. A result
// adds its own fields (tune: wall time, replayed evaluations; simulate and evaluate: the
// study files, overrides and seed).
#include <nlohmann/json.hpp>

#include "report/provenance.hpp"
#include "sim/simulation.hpp"

namespace smctune {

nlohmann::json provenance_json(const Provenance& provenance);

/// The rig a run simulated (model.md §8): "ideal", or every sensor, velocity-estimator and
/// actuator setting by its [rig] key (rate_limit null for none).
nlohmann::json rig_json(const RigSettings& rig, const VelocityEstimatorSettings& velocity);

}  // namespace smctune
