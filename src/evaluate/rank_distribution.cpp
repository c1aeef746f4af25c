// Parts of rank_distribution.hpp shared by the MPI and the one-process implementations
// (rank_distribution_mpi.cpp, rank_distribution_serial.cpp).
#include "evaluate/rank_distribution.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <string>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "util/study_error.hpp"

namespace smctune {

std::size_t guided_chunk(std::size_t remaining, std::size_t claimants) {
  if (remaining == 0) return 0;
  const std::size_t share = 4 * std::max<std::size_t>(claimants, 1);
  return std::max<std::size_t>(1, (remaining + share - 1) / share);
}

UnitRange block_of(std::size_t n, int rank, int ranks) {
  if (ranks < 1 || rank < 0 || rank >= ranks)
    throw std::invalid_argument("block_of: rank " + std::to_string(rank) + " outside [0, " + std::to_string(ranks) + ")");
  const auto r = static_cast<std::size_t>(rank), p = static_cast<std::size_t>(ranks);
  const std::size_t base = n / p, extra = n % p;
  const std::size_t begin = r * base + (r < extra ? r : extra);
  return {begin, begin + base + (r < extra ? 1 : 0)};
}

std::vector<UnitRange> UnitLedger::first_chunks(std::size_t total, int rank, int ranks, std::size_t threads) {
  UnitLedger fresh(total, ranks);  // the same takes the constructor makes for rank r
  std::vector<UnitRange> chunks;
  for (std::size_t t = 0; t < threads; ++t)
    if (const UnitRange chunk = fresh.take_home(rank, threads); !chunk.empty()) chunks.push_back(chunk);
  return chunks;
}

UnitLedger::UnitLedger(std::size_t total, int ranks, std::size_t first_threads) : total_(total) {
  for (int r = 0; r < ranks; ++r) {
    unclaimed_.push_back(block_of(total, r, ranks));
    started_.push_back(false);
  }
  for (int r = 1; r < ranks; ++r)  // the workers' first chunks (first_chunks), granted
    for (std::size_t t = 0; t < first_threads; ++t) take_home_locked(r, first_threads);
}

UnitRange UnitLedger::take_home_locked(int rank, std::size_t threads) {
  if (rank < 0 || static_cast<std::size_t>(rank) >= unclaimed_.size())
    throw std::invalid_argument("UnitLedger: rank " + std::to_string(rank) + " outside [0, " +
                                std::to_string(unclaimed_.size()) + ")");
  UnitRange& home = unclaimed_[static_cast<std::size_t>(rank)];
  started_[static_cast<std::size_t>(rank)] = true;
  const UnitRange chunk{home.begin, home.begin + guided_chunk(home.size(), threads)};
  home.begin = chunk.end;
  return chunk;
}

UnitRange UnitLedger::take_home(int rank, std::size_t threads) {
  std::lock_guard lock(mutex_);
  return take_home_locked(rank, threads);
}

UnitRange UnitLedger::take(int rank, std::size_t threads) {
  std::lock_guard lock(mutex_);
  if (const UnitRange own = take_home_locked(rank, threads); !own.empty()) return own;
  UnitRange* fullest = nullptr;
  for (std::size_t r = 0; r < unclaimed_.size(); ++r)
    if (started_[r] && (fullest == nullptr || unclaimed_[r].size() > fullest->size())) fullest = &unclaimed_[r];
  if (fullest == nullptr || fullest->empty()) return {};
  const UnitRange chunk{fullest->end - guided_chunk(fullest->size(), threads), fullest->end};
  fullest->end = chunk.begin;
  return chunk;
}

bool UnitLedger::exhausted() {
  std::lock_guard lock(mutex_);
  return std::all_of(unclaimed_.begin(), unclaimed_.end(), [](const UnitRange& b) { return b.empty(); });
}

void UnitLedger::close() {
  std::lock_guard lock(mutex_);
  for (UnitRange& block : unclaimed_) block.begin = block.end;
}

std::size_t thread_limit() {
  const std::size_t arena = static_cast<std::size_t>(tbb::this_task_arena::max_concurrency());
  const std::size_t allowed = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return std::max<std::size_t>(1, std::min(arena, allowed));
}

namespace {
constexpr const char* kDebugFailureVariables[] = {"SMCTUNE_DEBUG_FAIL_RANK", "SMCTUNE_DEBUG_FAIL_CLAIM"};

// True when the debug variable `name` is set to exactly `rank`.
bool debug_variable_names(const char* name, int rank) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return false;
  char* end = nullptr;
  const long failing = std::strtol(value, &end, 10);
  return *end == '\0' && failing == rank;
}
}  // namespace

void check_debug_failure_option() {
  for (const char* name : kDebugFailureVariables) {
    const char* value = std::getenv(name);
    if (value == nullptr || *value == '\0') continue;
    const char* end = value + std::strlen(value);
    long rank = -1;
    const auto [stop, error] = std::from_chars(value, end, rank);
    if (error != std::errc() || stop != end || rank < 0 || rank >= rank_count())
      throw StudyError(std::string(name) + "=" + value + ": rule an integer rank 0 <= R < N (N = " +
                       std::to_string(rank_count()) + ", the ranks of this run), got '" + value + "'");
  }
}

namespace detail {

void throw_if_debug_failure(int rank) {
  if (debug_variable_names("SMCTUNE_DEBUG_FAIL_RANK", rank))
    throw std::runtime_error("injected failure on rank " + std::to_string(rank) + " (SMCTUNE_DEBUG_FAIL_RANK=" +
                             std::getenv("SMCTUNE_DEBUG_FAIL_RANK") + ")");
}

void throw_if_debug_claim_failure(int rank, std::size_t claims_so_far) {
  if (claims_so_far == 1 && debug_variable_names("SMCTUNE_DEBUG_FAIL_CLAIM", rank))
    throw std::runtime_error("injected failure in a claim on rank " + std::to_string(rank) +
                             " (SMCTUNE_DEBUG_FAIL_CLAIM=" + std::getenv("SMCTUNE_DEBUG_FAIL_CLAIM") + ")");
}

}  // namespace detail
}  // namespace smctune
