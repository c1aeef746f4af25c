#pragma once
// Provenance of a run, gathered once per command: the git commit the executable was
// built from and whether tracked files were modified at that build (recorded by
// cmake/git_revision.cmake at every build; "unknown" and false when built outside a
// checkout or without git), the versions of smctune and of the libraries it was built
// with, the compiler, --threads and --resume. No subprocess is started.
#include <string>

#include "report/provenance.hpp"
#include "study/study.hpp"

namespace smctune::cli {

/// Also the run's two seeds (Study::search_seed, Study::seed).
Provenance gather_provenance(int threads, bool resumed, const Study& study);

/// Kept by main() for the provenance of the run reports: argv as given.
void remember_command_line(int argc, char** argv);
/// The remembered argv as one shell line (words with special characters single-quoted).
std::string command_line();

}  // namespace smctune::cli
