// rank_distribution.hpp over MPI (compiled when CMake finds MPI and SMCTUNE_WITH_MPI is
// on). The protocol is the header's: broadcast request, every rank handles it, gather
// the replies in rank order on rank 0.
#include "evaluate/rank_distribution.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include <mpi.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

namespace smctune {
namespace {

bool g_initialised_here = false;
int g_rank = 0;
int g_size = 1;
std::mutex g_exchange;  // one exchange at a time (MPI_THREAD_SERIALIZED)

constexpr char kStopRequest = '\0';

// Fixed-size header of a request: kind, rank 0's thread limit (0: each rank's default),
// the payload size in bytes, the request's work units (0: none to claim) and the threads
// every rank's first chunks are for (UnitLedger::first_chunks: rank 0's thread count).
struct RequestHeader {
  std::int64_t kind = 0;
  std::int64_t threads = 0;
  std::int64_t size = 0;
  std::int64_t units = 0;
  std::int64_t first_threads = 0;
};
constexpr int kHeaderCount = 5;  // int64 fields of RequestHeader

// Point-to-point messages of a request with units (protocol step 2), on MPI_COMM_WORLD,
// whose collectives never match them.
constexpr int kClaimTag = 1;  // worker -> 0: {kind (below), the worker's threads}
constexpr int kGrantTag = 2;  // 0 -> worker: {begin, end} of the units granted, or below
constexpr std::int64_t kIdleClaim = 1;   // the worker has nothing to do: its home, else another's end
constexpr std::int64_t kDoneMessage = 2;  // the worker claims no more (its handler ended early)
constexpr std::int64_t kAheadClaim = 3;  // the worker still computes: its home block only
// Grants: a non-empty range; {0, 0}: nothing is left anywhere (the worker is counted
// out); {-1, -1} (an ahead claim only): its home block is empty, claim again when idle.
constexpr std::int64_t kRetryWhenIdle = -1;

bool launched_by_mpi_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

void demand_mpi(int code, const char* call) {
  // MPI_COMM_WORLD's default handler (MPI_ERRORS_ARE_FATAL) aborts first; this is the
  // always-on check for a handler that returns instead.
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI call failed: ") + call);
}

int count_of(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("rank message of " + std::to_string(bytes) + " bytes exceeds MPI's int count");
  return static_cast<int>(bytes);
}

// Completes `request` without holding a core: Open MPI's blocking calls poll, so a
// worker waiting in MPI_Bcast for the next request (while rank 0 runs the optimiser,
// writes results or runs gnuplot) kept its core at 100 %. Here: a few hundred MPI_Test
// calls (a request that follows at once costs no sleep), then sleeps that double from
// 20 us to 250 us between tests: a request waits at most 250 us for a waiting rank to
// see it (more over many ranks if Open MPI forwards the broadcast along a tree of
// sleeping ranks: one such delay per level). Measured on a one-scenario tune over 2
// ranks: the idle rank's core at a few per cent instead of 100 %, the tune's wall time
// within the machine's noise.
// `spins` lowers the number of tests before the first sleep (rank 0 answering claims
// after its own work is done: each test takes a core a worker may need).
void wait_without_spinning(MPI_Request& request, const char* call, MPI_Status* status = MPI_STATUS_IGNORE,
                           int spins = 256) {
  int done = 0;
  std::chrono::microseconds pause{20};
  for (int tests = 0;; ++tests) {
    demand_mpi(MPI_Test(&request, &done, status), call);
    if (done) return;
    if (tests < spins) continue;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds{250});
  }
}

// The request header, broadcast from rank 0 (nonblocking on every rank, as MPI requires
// of a collective's participants; the waiting ranks wait without spinning).
void broadcast_header(RequestHeader& header) {
  MPI_Request request = MPI_REQUEST_NULL;
  demand_mpi(MPI_Ibcast(&header, kHeaderCount, MPI_INT64_T, 0, MPI_COMM_WORLD, &request), "MPI_Ibcast(request header)");
  if (g_rank == 0) demand_mpi(MPI_Wait(&request, MPI_STATUS_IGNORE), "MPI_Wait(request header)");
  else wait_without_spinning(request, "MPI_Test(request header)");
}

// rank 0's TBB limit as the workers should apply it: 0 when it is the default.
std::int64_t current_thread_limit() {
  const std::size_t active = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return active == static_cast<std::size_t>(tbb::info::default_concurrency()) ? 0 : static_cast<std::int64_t>(active);
}

void broadcast_request(char kind, std::string_view payload, std::size_t units = 0, std::size_t first_threads = 0) {
  RequestHeader header{kind, current_thread_limit(), static_cast<std::int64_t>(payload.size()),
                       static_cast<std::int64_t>(units), static_cast<std::int64_t>(first_threads)};
  broadcast_header(header);
  if (!payload.empty())
    demand_mpi(MPI_Bcast(const_cast<char*>(payload.data()), count_of(payload.size()), MPI_CHAR, 0, MPI_COMM_WORLD),
               "MPI_Bcast(request)");
}

struct Reply {
  bool ok = true;
  std::string bytes;  // the payload, or the error message
};

// Collective: every rank contributes its reply; rank 0 receives all, in rank order.
std::vector<Reply> gather_replies(const Reply& mine) {
  std::int64_t head[2] = {mine.ok ? 1 : 0, static_cast<std::int64_t>(mine.bytes.size())};
  std::vector<std::int64_t> heads(g_rank == 0 ? 2 * static_cast<std::size_t>(g_size) : 0);
  // A worker that finished its block waits here for rank 0 without spinning; rank 0,
  // on the critical path, waits in MPI_Wait (no added latency per exchange).
  MPI_Request request = MPI_REQUEST_NULL;
  demand_mpi(MPI_Igather(head, 2, MPI_INT64_T, heads.data(), 2, MPI_INT64_T, 0, MPI_COMM_WORLD, &request),
             "MPI_Igather(reply)");
  if (g_rank == 0) demand_mpi(MPI_Wait(&request, MPI_STATUS_IGNORE), "MPI_Wait(reply)");
  else wait_without_spinning(request, "MPI_Test(reply)");
  std::vector<int> counts, displacements;
  std::string all;
  if (g_rank == 0) {
    std::size_t total = 0;
    for (int r = 0; r < g_size; ++r) {
      counts.push_back(count_of(static_cast<std::size_t>(heads[2 * r + 1])));
      displacements.push_back(count_of(total));
      total += static_cast<std::size_t>(heads[2 * r + 1]);
    }
    all.resize(total);
  }
  demand_mpi(MPI_Gatherv(const_cast<char*>(mine.bytes.data()), count_of(mine.bytes.size()), MPI_CHAR, all.data(),
                         counts.data(), displacements.data(), MPI_CHAR, 0, MPI_COMM_WORLD),
             "MPI_Gatherv(reply)");
  std::vector<Reply> replies;
  if (g_rank == 0)
    for (int r = 0; r < g_size; ++r)
      replies.push_back({heads[2 * r] == 1, all.substr(static_cast<std::size_t>(displacements[r]),
                                                        static_cast<std::size_t>(counts[r]))});
  return replies;
}

// Rank 0's own part of an exchange: its reply, or the error reply with `failure` set.
// Isolated: a task of this thread's parallel loops never starts another exchange.
Reply run_own_part(const std::function<std::string()>& local, std::exception_ptr& failure) {
  try {
    detail::throw_if_debug_failure(0);
    return {true, tbb::this_task_arena::isolate(local)};
  } catch (const std::exception& e) {
    failure = std::current_exception();
    return {false, e.what()};
  } catch (...) {
    failure = std::current_exception();
    return {false, "unknown exception"};
  }
}

// Rank 0: every rank's payload in rank order, or rank 0's own failure rethrown, or
// RankError naming the lowest rank that failed.
std::vector<std::string> payloads_of(std::vector<Reply> replies, const std::exception_ptr& own_failure) {
  if (own_failure) std::rethrow_exception(own_failure);
  std::vector<std::string> out;
  for (int r = 0; r < g_size; ++r) {
    if (!replies[r].ok)
      throw RankError("rank " + std::to_string(r) + " of " + std::to_string(g_size) + ": " + replies[r].bytes);
    out.push_back(std::move(replies[r].bytes));
  }
  return out;
}

// A worker's claims (protocol step 2), one chunk ahead: a claim message to rank 0 and
// its grant, and as soon as a grant is taken the claim of the next chunk is sent, so
// its answer arrives while this rank computes (the rank's threads share the one claim in
// flight; MPI_THREAD_SERIALIZED: they take turns through the mutex). A claim ahead of
// need takes only this rank's own home block (rank 0 answers "claim again when idle"
// once it is empty), so no unit of a busy rank moves to one that is still busy; a
// worker with nothing to run claims as idle and may take another's. Once a grant is empty
// nothing more is asked; finish() completes a claim still in flight and tells rank 0
// the worker is done when it stopped before an empty grant (its handler failed).
class WorkerClaims : public UnitClaims {
 public:
  /// A request without units: every claim is empty and nothing is ever sent.
  WorkerClaims() = default;
  /// A request with units: `first` are this rank's first chunks, granted by the ledger's
  /// construction on rank 0 (UnitLedger::first_chunks), run without a message.
  WorkerClaims(std::vector<UnitRange> first, std::int64_t threads)
      : ended_(false), first_(std::move(first)), threads_(threads) {}
  WorkerClaims(const WorkerClaims&) = delete;
  WorkerClaims& operator=(const WorkerClaims&) = delete;

  UnitRange claim() override {
    std::lock_guard lock(mutex_);
    if (ended_) return {};
    detail::throw_if_debug_claim_failure(g_rank, claims_++);
    if (next_first_ < first_.size()) {
      if (!in_flight_) send_claim(kAheadClaim);  // what follows, answered while the first chunks run
      return first_[next_first_++];
    }
    if (!in_flight_) send_claim(kIdleClaim);
    std::optional<UnitRange> range;
    while (!(range = receive_grant())) send_claim(kIdleClaim);  // home empty: now idle, ask again
    ended_ = range->empty();
    if (!ended_) send_claim(kAheadClaim);  // the next chunk's claim, answered while this one runs
    return *range;
  }

  void finish() {
    std::lock_guard lock(mutex_);
    if (ended_) return;
    ended_ = true;
    if (in_flight_) {
      const std::optional<UnitRange> range = receive_grant();
      if (range && range->empty()) return;  // rank 0 counted this rank out
    }
    const std::int64_t message[2] = {kDoneMessage, 0};
    demand_mpi(MPI_Send(message, 2, MPI_INT64_T, 0, kClaimTag, MPI_COMM_WORLD), "MPI_Send(done)");
  }

 private:
  void send_claim(std::int64_t kind) {
    message_[0] = kind;
    message_[1] = threads_;
    demand_mpi(MPI_Send(message_, 2, MPI_INT64_T, 0, kClaimTag, MPI_COMM_WORLD), "MPI_Send(claim)");
    demand_mpi(MPI_Irecv(grant_, 2, MPI_INT64_T, 0, kGrantTag, MPI_COMM_WORLD, &request_), "MPI_Irecv(grant)");
    in_flight_ = true;
  }
  // The answer to the claim in flight: a range (empty: none left), or nothing for "claim
  // again when idle".
  std::optional<UnitRange> receive_grant() {
    wait_without_spinning(request_, "MPI_Test(grant)");
    in_flight_ = false;
    if (grant_[0] == kRetryWhenIdle && grant_[1] == kRetryWhenIdle) return std::nullopt;
    if (grant_[0] < 0 || grant_[1] < grant_[0]) throw std::runtime_error("rank message: malformed grant of units");
    return UnitRange{static_cast<std::size_t>(grant_[0]), static_cast<std::size_t>(grant_[1])};
  }

  std::mutex mutex_;
  bool ended_ = true;
  bool in_flight_ = false;
  std::vector<UnitRange> first_;
  std::size_t next_first_ = 0;
  std::size_t claims_ = 0;  // calls of claim(), for the debug option
  std::int64_t threads_ = 1;
  std::int64_t message_[2] = {0, 0};
  std::int64_t grant_[2] = {0, 0};
  MPI_Request request_ = MPI_REQUEST_NULL;
};

// Rank 0's claims: its own threads take from the ledger directly. The workers' claims
// are answered by whichever thread of rank 0 gets to them first: an answering thread of
// its own while rank 0 computes (answer_while_computing: tests, sleeping 20 us doubling
// to 1 ms between tests while none arrives), rank 0's computing threads between two of
// their units and at each claim, and, once rank 0's part is done, the calling thread
// (serve_rest, until every worker has had an empty range or said it is done; hand_over
// wakes the answering thread so that it ends at once rather than at its next test).
// The computing threads cover a machine whose cores all compute, where the answering
// thread, once asleep, waits for a time slice (on 2 busy cores: milliseconds); the
// answering thread covers a rank 0 whose units are long while a worker's are short (the
// worker would otherwise hear from rank 0 once per unit). Measured on 2 cores (docs/
// cluster.md): without the answering thread a worker with short units got one chunk per
// unit of rank 0; with its sleep capped at 250 us instead of 1 ms, and without the hand
// over (the join waited for its sleep), a balanced tune was 5-14 % slower than blocks.
// Whoever holds the mutex answers (MPI_THREAD_SERIALIZED); the others go on.
class RankZeroClaims : public UnitClaims {
 public:
  // A request without units: the workers never claim, so no worker is open.
  RankZeroClaims(UnitLedger& ledger, std::size_t threads)
      : ledger_(ledger), threads_(threads), open_(ledger.total() > 0 ? g_size - 1 : 0) {
    if (open_ > 0) post_receive();
  }
  RankZeroClaims(const RankZeroClaims&) = delete;
  RankZeroClaims& operator=(const RankZeroClaims&) = delete;

  UnitRange claim() override {
    answer_arrived();
    detail::throw_if_debug_claim_failure(0, claims_++);
    return ledger_.take(0, threads_);
  }
  void between_units() override { answer_arrived(); }

  /// The answering thread's loop: answers claims, sleeping 20 us doubling to 1 ms between
  /// tests while none arrives, until every worker is done or hand_over() is called.
  void answer_while_computing() {
    std::unique_lock lock(mutex_);
    std::chrono::microseconds pause{20};
    while (open_ > 0 && !handed_over_) {
      if (answer_arrived_locked()) pause = std::chrono::microseconds{20};
      if (open_ == 0) break;
      woken_.wait_for(lock, pause, [this] { return handed_over_; });
      pause = std::min(pause * 2, std::chrono::microseconds{1000});
    }
  }
  /// Rank 0's own part is over: wakes the answering thread, which returns at once.
  void hand_over() {
    {
      std::lock_guard lock(mutex_);
      handed_over_ = true;
    }
    woken_.notify_all();
  }
  /// The calling thread answers every claim still to come (after hand_over and the join).
  void serve_rest() {
    std::lock_guard lock(mutex_);
    while (open_ > 0) {
      wait_without_spinning(request_, "MPI_Test(claim)", &status_, 16);
      answer();
    }
  }

 private:
  void post_receive() {
    demand_mpi(MPI_Irecv(message_, 2, MPI_INT64_T, MPI_ANY_SOURCE, kClaimTag, MPI_COMM_WORLD, &request_),
               "MPI_Irecv(claim)");
  }
  void answer_arrived() {
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (lock.owns_lock()) answer_arrived_locked();  // else another thread is answering
  }
  // Answers every claim that has arrived; true when there was one.
  bool answer_arrived_locked() {
    bool any = false;
    int arrived = 0;
    while (open_ > 0) {
      demand_mpi(MPI_Test(&request_, &arrived, &status_), "MPI_Test(claim)");
      if (!arrived) break;
      answer();
      any = true;
    }
    return any;
  }
  // The claim in message_ (from status_.MPI_SOURCE) has arrived: grant it, or count the
  // worker out; then wait for the next one while a worker is still open.
  void answer() {
    if (message_[0] == kDoneMessage) {
      --open_;
    } else {
      const std::size_t threads = message_[1] > 0 ? static_cast<std::size_t>(message_[1]) : 1;
      const bool ahead = message_[0] == kAheadClaim;
      const UnitRange range = ahead ? ledger_.take_home(status_.MPI_SOURCE, threads) : ledger_.take(status_.MPI_SOURCE, threads);
      std::int64_t grant[2] = {static_cast<std::int64_t>(range.begin), static_cast<std::int64_t>(range.end)};
      if (range.empty() && ahead && !ledger_.exhausted()) {
        grant[0] = grant[1] = kRetryWhenIdle;
      } else if (range.empty()) {
        --open_;
        grant[0] = grant[1] = 0;
      }
      demand_mpi(MPI_Send(grant, 2, MPI_INT64_T, status_.MPI_SOURCE, kGrantTag, MPI_COMM_WORLD), "MPI_Send(grant)");
    }
    if (open_ > 0) post_receive();
  }

  UnitLedger& ledger_;
  std::size_t threads_;
  std::mutex mutex_;
  std::condition_variable woken_;
  bool handed_over_ = false;
  std::atomic<std::size_t> claims_{0};  // calls of claim(), for the debug option
  int open_;  // workers that may still claim
  std::int64_t message_[2] = {0, 0};
  MPI_Request request_ = MPI_REQUEST_NULL;
  MPI_Status status_{};
};

}  // namespace

bool built_with_mpi() { return true; }
int rank_count() { return g_size; }
int this_rank() { return g_rank; }

RankSession::RankSession(int& argc, char**& argv) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised || !launched_by_mpi_launcher()) return;
  int provided = 0;
  demand_mpi(MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
  g_initialised_here = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  if (provided < MPI_THREAD_SERIALIZED && g_size > 1) {
    // The optimiser may call the evaluator from a thread other than main's.
    if (g_rank == 0) std::fputs("smctune: MPI does not provide MPI_THREAD_SERIALIZED\n", stderr);
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
}

RankSession::~RankSession() {
  if (!g_initialised_here) return;
  try {
    if (g_rank == 0 && g_size > 1) {
      std::lock_guard lock(g_exchange);
      broadcast_request(kStopRequest, {});
    }
  } catch (...) {
    MPI_Abort(MPI_COMM_WORLD, 1);  // last resort: the workers would wait forever
  }
  MPI_Finalize();
  g_initialised_here = false;
  g_rank = 0;
  g_size = 1;
}

int RankSession::serve(const RequestHandler& handler) {
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  std::signal(SIGUSR1, SIG_IGN);  // mpirun forwards it to every rank: rank 0's interrupt
  for (;;) {
    RequestHeader header;
    broadcast_header(header);
    if (header.kind == kStopRequest) return 0;
    std::string payload(static_cast<std::size_t>(header.size), '\0');
    if (!payload.empty())
      demand_mpi(MPI_Bcast(payload.data(), count_of(payload.size()), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast(request)");
    Reply reply;
    std::optional<WorkerClaims> claims;
    try {
      std::optional<tbb::global_control> threads;
      if (header.threads > 0)
        threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(header.threads));
      if (header.units > 0)
        claims.emplace(UnitLedger::first_chunks(static_cast<std::size_t>(header.units), g_rank, g_size,
                                                static_cast<std::size_t>(std::max<std::int64_t>(header.first_threads, 1))),
                       static_cast<std::int64_t>(thread_limit()));
      else
        claims.emplace();
      detail::throw_if_debug_failure(g_rank);
      reply.bytes = handler(static_cast<char>(header.kind), payload, *claims);
    } catch (const std::exception& e) {
      reply = {false, e.what()};
    } catch (...) {
      reply = {false, "unknown exception"};
    }
    if (header.units > 0) {  // rank 0 must hear from this rank before the gather
      if (!claims) claims.emplace(std::vector<UnitRange>{}, 1);
      claims->finish();
    }
    gather_replies(reply);
  }
}

std::vector<std::string> exchange_with_ranks(char kind, std::string_view payload,
                                             const std::function<std::string()>& local) {
  if (g_size == 1) {
    detail::throw_if_debug_failure(0);
    return {local()};
  }
  if (kind == kStopRequest) throw std::invalid_argument("exchange_with_ranks: kind 0 is the stop request");
  std::lock_guard lock(g_exchange);
  broadcast_request(kind, payload);
  std::exception_ptr own_failure;
  const Reply mine = run_own_part(local, own_failure);
  return payloads_of(gather_replies(mine), own_failure);  // rank 0 always takes part in the gather
}

std::vector<std::string> exchange_with_claims(char kind, std::string_view payload, std::size_t units,
                                              const std::function<std::string(UnitClaims&)>& local) {
  const std::size_t threads = thread_limit();
  UnitLedger ledger(units, g_size, threads);
  if (g_size == 1) {
    detail::throw_if_debug_failure(0);
    LedgerClaims claims(ledger, 0, threads);
    return {local(claims)};
  }
  if (kind == kStopRequest) throw std::invalid_argument("exchange_with_claims: kind 0 is the stop request");
  std::lock_guard lock(g_exchange);
  broadcast_request(kind, payload, units, threads);  // the workers' first chunks are for `threads`
  // Rank 0's threads and its answering thread take turns at MPI through the claims' mutex
  // (the exchange's lock keeps every other exchange out). No units: the workers claim
  // nothing and send nothing, and no answering thread is needed.
  std::exception_ptr own_failure;
  RankZeroClaims claims(ledger, threads);
  std::thread answering;
  // After the broadcast the workers wait for grants and for the gather: a failure of the
  // protocol itself (an MPI error, no thread to be had) cannot be handed back to the
  // optimiser without leaving them out of step, so it ends the job (MPI_Abort, the
  // message on stderr) rather than hang it. A failure of rank 0's own part is a reply.
  const auto abort_job = [](const char* what) {
    std::fprintf(stderr, "smctune: error: rank 0: %s; ending every rank\n", what);
    MPI_Abort(MPI_COMM_WORLD, 1);
  };
  try {
    if (units > 0)
      answering = std::thread([&] {
        try {
          claims.answer_while_computing();
        } catch (const std::exception& e) {
          abort_job(e.what());
        }
      });
  } catch (const std::exception& e) {
    abort_job(e.what());
  }
  const Reply mine = run_own_part([&] { return local(claims); }, own_failure);
  if (own_failure) ledger.close();  // the workers' further claims get nothing to do
  claims.hand_over();
  if (answering.joinable()) answering.join();
  try {
    claims.serve_rest();  // until every worker has had its empty range or said it is done
  } catch (const std::exception& e) {
    abort_job(e.what());
  }
  return payloads_of(gather_replies(mine), own_failure);
}

}  // namespace smctune
