#pragma once
// Distribution of work over MPI ranks (`mpirun -np N smctune ...`, `srun smctune ...`).
//
// Roles: rank 0 runs the program (study, optimiser, every file, all stdout); every other
// rank is a worker that serves requests until rank 0 stops it. The evaluator
// (evaluate/evaluator.hpp) is the only user: a request is "set up this scenario set" or
// "run your block of scenarios with these gains", a reply the block's outcome slots.
//
// Protocol: every exchange is collective over MPI_COMM_WORLD, in one fixed order, so
// there are no tags and no message can overtake another:
//   1. rank 0 broadcasts the request (a header {kind, thread limit, payload size} with
//      MPI_Ibcast, which the workers wait for without spinning, then the payload bytes
//      with MPI_Bcast);
//   2. every rank, rank 0 included, handles it; an exception becomes an error reply;
//   3. rank 0 gathers every reply in rank order (MPI_Igather of {ok, size}, the workers
//      again waiting without spinning, then MPI_Gatherv of the bytes: the payload, or the
//      error message).
// The evaluator's requests (evaluate/evaluator.cpp): set up a scenario set, evaluate one
// controller (each rank its block), evaluate a generation (each rank its share), release.
// Rank 0 then rethrows the first failure (lowest rank) as RankError; the workers stay
// in their loop, so a failure anywhere ends the run through rank 0 (exit 1, message on
// stderr), never by a hang. The stop request (sent by ~RankSession on rank 0, on every
// exit path that unwinds main) ends the worker loops; each rank then calls
// MPI_Finalize. A rank that dies without replying (signal, abort) is MPI's to handle:
// mpirun ends the whole job.
//
// Threads: every rank runs its block with rank 0's TBB thread limit (`--threads`, sent in
// each request header; none given: each rank uses its own cores), so a run is
// "ranks x threads".
//
// Without MPI (built without it, or not launched by mpirun/srun: no OMPI_COMM_WORLD_SIZE,
// PMIX_RANK, PMI_RANK or PMI_SIZE in the environment), there is one rank and
// exchange_with_ranks() is a call of `local`.
//
// Debug option (documented in docs/cluster.md): the environment variable
// SMCTUNE_DEBUG_FAIL_RANK=r makes rank r throw instead of handling any request, to test
// that a failing rank ends the run with its message; a value that is not a rank of the
// run (not an integer, negative, >= the number of ranks) is refused at the start
// (check_debug_failure_option, exit code 2), never ignored.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace smctune {

/// Half-open range [begin, end) of scenario indices.
struct ScenarioBlock {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t size() const { return end - begin; }
};

/// Rank `rank`'s block of n scenarios over `ranks` ranks: contiguous and in rank order
/// (block r ends where block r + 1 begins; block 0 begins at 0, the last ends at n); the
/// first n % ranks ranks hold n / ranks + 1 scenarios, the others n / ranks. Throws
/// std::invalid_argument unless 0 <= rank < ranks.
ScenarioBlock block_of(std::size_t n, int rank, int ranks);

/// A request failed on some rank; what() is "rank R of N: <the rank's message>".
class RankError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// True when this binary was built with MPI (SMCTUNE_WITH_MPI).
bool built_with_mpi();

/// Number of ranks and this process's rank: 1 and 0 unless a RankSession initialised MPI.
int rank_count();
int this_rank();

/// A worker's handling of one request: request payload -> reply payload. Throws on
/// failure; the exception's message reaches rank 0.
using RequestHandler = std::function<std::string(char kind, std::string_view payload)>;

/// MPI for the process's lifetime: construct first thing in main, keep until it returns.
class RankSession {
 public:
  /// Initialises MPI (MPI_THREAD_SERIALIZED) when launched by mpirun or srun.
  RankSession(int& argc, char**& argv);
  /// Rank 0: stops the workers; every rank: MPI_Finalize. Never throws.
  ~RankSession();
  RankSession(const RankSession&) = delete;
  RankSession& operator=(const RankSession&) = delete;

  bool is_worker() const { return this_rank() != 0; }

  /// Workers: serves rank 0's requests with `handler` until the stop request; SIGINT,
  /// SIGTERM and SIGUSR1 are ignored meanwhile (rank 0 decides when the run ends).
  /// Returns 0.
  int serve(const RequestHandler& handler);
};

/// Rank 0: sends request (kind, payload) to every worker, runs `local` for rank 0's own
/// share, and returns every rank's reply in rank order (element 0: local's result).
/// Throws RankError naming the first rank (lowest) that failed, rank 0 included. With
/// one rank: {local()}, exceptions unchanged. Serialised: one exchange at a time.
std::vector<std::string> exchange_with_ranks(char kind, std::string_view payload,
                                             const std::function<std::string()>& local);

/// Refuses, with StudyError "SMCTUNE_DEBUG_FAIL_RANK=<v>: rule an integer rank
/// 0 <= R < N (N = <ranks>, the ranks of this run), got '<v>'", a debug value that names
/// no rank of this run; nothing when it is unset or empty. main calls it on rank 0 before
/// the verb runs.
void check_debug_failure_option();

namespace detail {
/// Throws std::runtime_error when SMCTUNE_DEBUG_FAIL_RANK names `rank` (debug option).
void throw_if_debug_failure(int rank);
}  // namespace detail

}  // namespace smctune
