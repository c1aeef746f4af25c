#pragma once
// Provenance of a run, gathered once per command: the git commit of the working
// directory and whether tracked files are modified (`git rev-parse`, `git status`;
// "unknown" and false outside a checkout or without git), the versions of smctune and
// of the libraries it was built with, the compiler, --threads and --resume.
#include <string>

#include "report/provenance.hpp"

namespace smctune::cli {

Provenance gather_provenance(int threads, bool resumed);

/// Kept by main() for the provenance of the run reports: argv as given.
void remember_command_line(int argc, char** argv);
/// The remembered argv as one shell line (words with special characters single-quoted).
std::string command_line();

}  // namespace smctune::cli
