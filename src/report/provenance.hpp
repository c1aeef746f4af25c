#pragma once
// Where and with what a result was computed: gathered once per run by the command line
// (src/cli/provenance.cpp) and written by report/ into a separate "provenance" object,
// outside which every output is byte-identical for the same study and seed.
#include <cstdint>
#include <string>

namespace smctune {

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

}  // namespace smctune
