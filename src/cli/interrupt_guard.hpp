#pragma once
// The interrupt of a long verb (tune, pareto): while an InterruptGuard lives, SIGINT sets
// its flag (the evaluation in progress finishes, the verb writes its partial result and
// exits 130); a second SIGINT restores the default action and kills the process.
//
// Under mpirun with several ranks SIGTERM and SIGUSR1 count as SIGINT on rank 0 (the
// workers ignore them, evaluate/rank_distribution_mpi.cpp; docs/cluster.md): mpirun
// turns a Ctrl-C into SIGTERM to every rank but then exits 1 whatever the ranks return
// (Open MPI treats its own SIGINT as an abort and cannot forward it), while it forwards
// SIGUSR1 to every rank and exits with rank 0's code: `kill -USR1 <mpirun>` ends the run
// with exit code 130. The previous actions come back when the guard goes. One guard at a
// time (the flag is the process's).
#include <atomic>
#include <csignal>

namespace smctune::cli {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// Set once a signal above arrived (cleared when the guard is made).
  const std::atomic<bool>* flag() const;

 private:
  bool ranks_;
  struct sigaction previous_ {};
  struct sigaction previous_term_ {};
  struct sigaction previous_usr1_ {};
};

}  // namespace smctune::cli
