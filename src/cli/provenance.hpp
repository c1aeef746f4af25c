#pragma once
// Provenance of a run, in one place: where and with what a result was computed, gathered
// once per command, and every "provenance" object the outputs carry, outside which each
// output is byte-identical for the same study and seeds (docs/study-inheritance.md
// "Provenance"). Gathered: the git commit the executable was built from and whether
// tracked files were modified at that build (recorded by cmake/git_revision.cmake at
// every build; "unknown" and false when built outside a checkout or without git), the
// versions of smctune and of the libraries it was built with, the C library, the
// compiler, the host, --threads, the MPI ranks, --resume, the two seeds. No subprocess is
// started. The library (report/) receives the objects built here as JSON and writes
// them where they belong (tuned.json, run.json, simulate.json, evaluate.json,
// validate.json).
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "study/study.hpp"
#include "tune/tuner.hpp"

namespace smctune::cli {

struct Provenance {
  std::string git_commit = "unknown";   // of the working directory, "unknown" outside a checkout
  bool git_dirty = false;               // tracked files modified
  std::string smctune;                  // versions
  std::string nlopt;
  std::string tbb;
  std::string eigen;
  std::string tomlplusplus;
  std::string nlohmann_json;
  std::string glibc;                    // C library: libm and libmvec, whose bits the results carry
  std::string compiler;
  int threads = 0;                      // --threads (0: all cores)
  int ranks = 1;                        // MPI ranks (mpirun -np; docs/cluster.md)
  bool resumed = false;                 // --resume
  std::string host;                     // gethostname(2)
  std::string backend = "scalar";       // --backend as run: scalar | batch (docs/batch-backend.md)
  int batch_width = 0;                  // lanes per batch (0: scalar)
  std::uint64_t search_seed = 1;        // the optimisers' seed (Study::search_seed, --seed)
  std::uint64_t scenario_seed = 1;      // the problem's: scenario draws, noise (Study::seed, --scenario-seed)
};

/// Also the run's two seeds (Study::search_seed, Study::seed).
Provenance gather_provenance(int threads, bool resumed, const Study& study);

/// Kept by main() for the provenance of the run reports: argv as given.
void remember_command_line(int argc, char** argv);
/// The remembered argv as one shell line (words with special characters single-quoted).
std::string command_line();

/// Every field of `provenance`: resumed, threads, mpi_ranks, backend, batch_width,
/// search_seed, scenario_seed, git_commit, git_dirty, the versions (smctune, nlopt, tbb,
/// eigen, tomlplusplus, nlohmann_json, glibc), compiler, host.
nlohmann::json provenance_json(const Provenance& provenance);

/// The rig a run simulated (model.md §8): "ideal", or every sensor, velocity-estimator and
/// actuator setting by its [rig] key (rate_limit null for none).
nlohmann::json rig_json(const RigSettings& rig, const VelocityEstimatorSettings& velocity);

/// tuned.json's: provenance_json and the run's wall time and replayed evaluations.
nlohmann::json tune_provenance_json(const Provenance& provenance, const TuneSummary& summary);

/// {"backend", "batch_width"} of a built evaluator: as it runs its set (the width it chose
/// for width 0 depends on the set and the cores, docs/batch-backend.md).
nlohmann::json simulator_json(const Evaluator& evaluator);

/// simulate.json's, evaluate.json's and validate.json's: what was run (the study's files:
/// path, size, FNV-1a 64 of the bytes as read; every --set in order; the problem seed and
/// whether --seed and --scenario-seed were given; the rig) and with what
/// (provenance_json without "resumed": these verbs never resume), then the fields of
/// `extra` (evaluate: simulator_json; validate: wall_time_s).
nlohmann::json run_provenance(const CommonOptions& options, const Study& study,
                              const nlohmann::json& extra = nlohmann::json::object());

/// run.json's: provenance_json without resumed, backend and batch_width, then `simulator`'s
/// fields ({"backend", "batch_width"} as the run's evaluator ran them; null: none), the
/// command line, the rig and the wall time.
nlohmann::json run_record_provenance(const CommonOptions& options, const Study& study, const nlohmann::json& simulator,
                                     double wall_time_s);

}  // namespace smctune::cli
