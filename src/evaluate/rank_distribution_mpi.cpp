// rank_distribution.hpp over MPI (compiled when CMake finds MPI and SMCTUNE_WITH_MPI is
// on). The protocol is the header's: broadcast request, every rank handles it, gather
// the replies in rank order on rank 0.
#include "evaluate/rank_distribution.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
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

// Fixed-size header of a request: kind, rank 0's thread limit (0: each rank's default)
// and the payload size in bytes.
struct RequestHeader {
  std::int64_t kind = 0;
  std::int64_t threads = 0;
  std::int64_t size = 0;
};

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
void wait_without_spinning(MPI_Request& request, const char* call) {
  int done = 0;
  std::chrono::microseconds pause{20};
  for (int tests = 0;; ++tests) {
    demand_mpi(MPI_Test(&request, &done, MPI_STATUS_IGNORE), call);
    if (done) return;
    if (tests < 256) continue;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds{250});
  }
}

// The request header, broadcast from rank 0 (nonblocking on every rank, as MPI requires
// of a collective's participants; the waiting ranks wait without spinning).
void broadcast_header(RequestHeader& header) {
  MPI_Request request = MPI_REQUEST_NULL;
  demand_mpi(MPI_Ibcast(&header, 3, MPI_INT64_T, 0, MPI_COMM_WORLD, &request), "MPI_Ibcast(request header)");
  if (g_rank == 0) demand_mpi(MPI_Wait(&request, MPI_STATUS_IGNORE), "MPI_Wait(request header)");
  else wait_without_spinning(request, "MPI_Test(request header)");
}

// rank 0's TBB limit as the workers should apply it: 0 when it is the default.
std::int64_t current_thread_limit() {
  const std::size_t active = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return active == static_cast<std::size_t>(tbb::info::default_concurrency()) ? 0 : static_cast<std::int64_t>(active);
}

void broadcast_request(char kind, std::string_view payload) {
  RequestHeader header{kind, current_thread_limit(), static_cast<std::int64_t>(payload.size())};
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
    try {
      detail::throw_if_debug_failure(g_rank);
      std::optional<tbb::global_control> threads;
      if (header.threads > 0)
        threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(header.threads));
      reply.bytes = handler(static_cast<char>(header.kind), payload);
    } catch (const std::exception& e) {
      reply = {false, e.what()};
    } catch (...) {
      reply = {false, "unknown exception"};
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
  Reply mine;
  std::exception_ptr own_failure;
  try {
    detail::throw_if_debug_failure(0);
    // Isolated: a task of this thread's parallel_for never starts another exchange.
    mine.bytes = tbb::this_task_arena::isolate(local);
  } catch (const std::exception& e) {
    own_failure = std::current_exception();
    mine = {false, e.what()};
  } catch (...) {
    own_failure = std::current_exception();
    mine = {false, "unknown exception"};
  }
  std::vector<Reply> replies = gather_replies(mine);  // rank 0 always takes part
  if (own_failure) std::rethrow_exception(own_failure);
  std::vector<std::string> out;
  for (int r = 0; r < g_size; ++r) {
    if (!replies[r].ok)
      throw RankError("rank " + std::to_string(r) + " of " + std::to_string(g_size) + ": " + replies[r].bytes);
    out.push_back(std::move(replies[r].bytes));
  }
  return out;
}

}  // namespace smctune
