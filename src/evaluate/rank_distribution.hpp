#pragma once
// Distribution of work over MPI ranks (`mpirun -np N smctune ...`, `srun smctune ...`).
//
// Roles: rank 0 runs the program (study, optimiser, every file, all stdout); every other
// rank is a worker that serves requests until rank 0 stops it. The evaluator
// (evaluate/evaluator.hpp) is the only user: a request is "set up this scenario set",
// "run these controllers" or "release the set", a reply the outcome slots a rank ran.
//
// Protocol: every exchange is collective over MPI_COMM_WORLD, in one fixed order:
//   1. rank 0 broadcasts the request (a header {kind, thread limit, payload size, units,
//      threads of the first chunks} with MPI_Ibcast, which the workers wait for without
//      spinning, then the payload bytes with MPI_Bcast);
//   2. every rank, rank 0 included, handles it; an exception becomes an error reply.
//      A request of `units` > 0 work units is shared out while it runs (dynamic load
//      balancing): every thread of every rank claims the next chunk when it has finished
//      its last (UnitClaims), from the ledger on rank 0 (UnitLedger: each rank its home
//      block first, then the back of the fullest block). Rank 0's threads take from it
//      directly. A worker starts on its first chunks, which the header lets it compute
//      (UnitLedger::first_chunks; the ledger counts them as granted), and claims more by
//      a point-to-point message to rank 0 (tag 1: {kind, threads}, the kind an idle
//      claim, a claim ahead of need or "done"; rank 0 answers on tag 2 with the range,
//      with "claim again when idle" for a claim ahead that its home block cannot serve,
//      or empty: nothing this rank may take is left), one chunk ahead:
//      the next claim goes out as soon as a chunk is taken, so its answer arrives while
//      the worker computes. On rank 0 an answering thread (sleeping between tests like a
//      waiting worker) and its computing threads between two units answer the claims,
//      until every worker has had its empty range or said it is done (a worker whose
//      handler failed says so): every unit is claimed exactly once and no rank waits for
//      a unit forever;
//   3. rank 0 gathers every reply in rank order (MPI_Igather of {ok, size}, the workers
//      again waiting without spinning, then MPI_Gatherv of the bytes: the payload, or the
//      error message).
// Ranks of equal speed run their home blocks, as a static split would; a slower rank (a
// busier node, scenarios that run the whole horizon while others fell early) is relieved
// of what it has not yet claimed of its block by the ranks that finished. What a rank
// has claimed stays its own: its current chunk and the one claimed ahead, each about a
// quarter of what was left of its block when claimed (docs/cluster.md gives the bound).
// Which rank ran a unit never changes its outcome: the evaluator places every unit's
// slots by the unit's index.
// Rank 0 then rethrows the first failure (lowest rank) as RankError; the workers stay
// in their loop, so a failure anywhere ends the run through rank 0 (exit 1, message on
// stderr), never by a hang. The stop request (sent by ~RankSession on rank 0, on every
// exit path that unwinds main) ends the worker loops; each rank then calls
// MPI_Finalize. A rank that dies without replying (signal, abort) is MPI's to handle:
// mpirun ends the whole job.
//
// Threads: every rank runs its part with rank 0's TBB thread limit (`--threads`, sent in
// each request header; none given: each rank uses its own cores), so a run is
// "ranks x threads".
//
// Without MPI (built without it, or not launched by mpirun/srun: no OMPI_COMM_WORLD_SIZE,
// PMIX_RANK, PMI_RANK or PMI_SIZE in the environment), there is one rank and
// exchange_with_ranks() is a call of `local`.
//
// Debug options (documented in docs/cluster.md): the environment variable
// SMCTUNE_DEBUG_FAIL_RANK=r makes rank r throw instead of handling any request, and
// SMCTUNE_DEBUG_FAIL_CLAIM=r makes rank r throw at its second claim of a request with
// units (its first chunk run, a worker's next claim in flight), to test that a failing
// rank ends the run with its message; a value that is not a rank of the run (not an
// integer, negative, >= the number of ranks) is refused at the start
// (check_debug_failure_option, exit code 2), never ignored.
#include <cstddef>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace smctune {

/// Half-open range [begin, end) of work units.
struct UnitRange {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t size() const { return end - begin; }
  bool empty() const { return begin == end; }
};

/// Guided self-scheduling: the units a claim gets when `remaining` are left for
/// `claimants` threads: ceil(remaining / (4 claimants)), at least 1, never more than
/// `remaining` (0 when none is left; claimants 0 counts as 1). Every claim takes at least
/// a quarter of a fair share of what is left, so U units take O(C log(U / C)) claims, and
/// the last ones are single units; a quarter rather than a half leaves more of a slow
/// rank's block to the ranks that finish early.
std::size_t guided_chunk(std::size_t remaining, std::size_t claimants);

/// The units of one request, claimed while it runs (protocol step 2). Thread-safe.
class UnitClaims {
 public:
  virtual ~UnitClaims() = default;
  /// The next units for the calling thread; empty once nothing this rank may take is left
  /// (and at every later call). Throws on an MPI failure (and for the debug option
  /// SMCTUNE_DEBUG_FAIL_CLAIM); the units a failing rank held are then lost, and its
  /// error reply ends the request.
  virtual UnitRange claim() = 0;
  /// Called by a claiming thread after each unit it ran: a chance to answer other ranks'
  /// claims (rank 0). Default: nothing.
  virtual void between_units() {}
};

/// The units of one request as rank 0 hands them out, under a mutex: [0, total) split
/// into home blocks, rank r's the contiguous block_of(total, r, ranks). A claim of rank r
/// (for one of its `threads` threads) takes the front of its home block, guided_chunk(
/// what is left of it, threads) units; once its block is empty it takes from the back of
/// the block with the most units left (the lowest rank of a tie) among the blocks whose
/// rank has begun them: guided_chunk(that rest, threads) units, so a rank that is done
/// early relieves the slowest (but never takes a block from a rank about to start on it:
/// rank 0 in the instant after its broadcast, when a worker with nothing of its own would
/// take rank 0's one unit and run it later than rank 0 would), and where
/// every rank runs at the same speed each runs its own block and nothing moves (what a
/// static split would do, without its wait for the slowest). Empty once nothing the rank
/// may take is left (every block empty, or only a block not yet begun, whose rank is about
/// to start on it). close() hands out nothing more (rank 0 failed: the rest would be wasted).
///
/// Every rank r > 0 starts with its first chunks already granted: first_chunks(total, r,
/// ranks, first_threads), the chunks its `first_threads` threads would claim first, which
/// the rank computes itself from the request header, so it starts without waiting for
/// the answer to a claim.
class UnitLedger {
 public:
  UnitLedger(std::size_t total, int ranks, std::size_t first_threads = 0);
  /// Up to `threads` successive guided chunks from the front of rank r's home block (the
  /// empty ones left out), the first grants of ranks r > 0.
  static std::vector<UnitRange> first_chunks(std::size_t total, int rank, int ranks, std::size_t threads);
  UnitRange take(int rank, std::size_t threads);
  /// The front of rank r's home block only (empty when it is): a claim made ahead of
  /// need, which must not take work another rank would run as soon (a worker claims its
  /// next chunk while it still computes; taking the end of a busy rank's block then would
  /// only move the wait).
  UnitRange take_home(int rank, std::size_t threads);
  /// True when every unit is claimed.
  bool exhausted();
  void close();
  std::size_t total() const { return total_; }

 private:
  UnitRange take_home_locked(int rank, std::size_t threads);
  std::mutex mutex_;
  std::size_t total_ = 0;
  std::vector<UnitRange> unclaimed_;  // per rank: what is left of its home block
  std::vector<bool> started_;         // per rank: has claimed (or was granted) from its block
};

/// Rank `rank`'s home block of n units over `ranks` ranks: contiguous and in rank order
/// (block r ends where block r + 1 begins; block 0 begins at 0, the last ends at n); the
/// first n % ranks ranks hold n / ranks + 1 units, the others n / ranks. Throws
/// std::invalid_argument unless 0 <= rank < ranks.
UnitRange block_of(std::size_t n, int rank, int ranks);

/// Claims of one rank of this process from a ledger, for its `threads` threads.
class LedgerClaims : public UnitClaims {
 public:
  LedgerClaims(UnitLedger& ledger, int rank, std::size_t threads) : ledger_(ledger), rank_(rank), threads_(threads) {}
  UnitRange claim() override { return ledger_.take(rank_, threads_); }

 private:
  UnitLedger& ledger_;
  int rank_;
  std::size_t threads_;
};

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

/// A worker's handling of one request: request payload -> reply payload, claiming the
/// request's units from `claims` (none: every claim is empty). Throws on failure; the
/// exception's message reaches rank 0.
using RequestHandler = std::function<std::string(char kind, std::string_view payload, UnitClaims& claims)>;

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

/// Refuses, with StudyError "<VARIABLE>=<v>: rule an integer rank 0 <= R < N (N =
/// <ranks>, the ranks of this run), got '<v>'", a value of SMCTUNE_DEBUG_FAIL_RANK or
/// SMCTUNE_DEBUG_FAIL_CLAIM that names no rank of this run; nothing when unset or empty.
/// main calls it on rank 0 before the verb runs.
void check_debug_failure_option();

/// Rank 0: as exchange_with_ranks, for a request of `units` work units shared out at run
/// time (protocol step 2): `local` runs rank 0's part, claiming units from the UnitClaims
/// it is given, as every worker's handler does; every unit is claimed once over all
/// ranks. With one rank: local(claims of all `units`), exceptions unchanged.
std::vector<std::string> exchange_with_claims(char kind, std::string_view payload, std::size_t units,
                                              const std::function<std::string(UnitClaims&)>& local);

/// The threads this process runs a parallel loop on: TBB's arena concurrency, at most
/// the active max_allowed_parallelism limit (`--threads`).
std::size_t thread_limit();

namespace detail {
/// Throws std::runtime_error when SMCTUNE_DEBUG_FAIL_RANK names `rank` (debug option).
void throw_if_debug_failure(int rank);
/// Throws std::runtime_error at the second claim of a request (claims_so_far == 1: its
/// first chunk run, a worker's next claim in flight) when SMCTUNE_DEBUG_FAIL_CLAIM names
/// `rank` (debug option: a failure in the middle of the claims).
void throw_if_debug_claim_failure(int rank, std::size_t claims_so_far);
}  // namespace detail

}  // namespace smctune
