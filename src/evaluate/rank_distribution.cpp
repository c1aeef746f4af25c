// Parts of rank_distribution.hpp shared by the MPI and the one-process implementations
// (rank_distribution_mpi.cpp, rank_distribution_serial.cpp).
#include "evaluate/rank_distribution.hpp"

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <string>

#include "util/study_error.hpp"

namespace smctune {

ScenarioBlock block_of(std::size_t n, int rank, int ranks) {
  if (ranks < 1 || rank < 0 || rank >= ranks)
    throw std::invalid_argument("block_of: rank " + std::to_string(rank) + " outside [0, " + std::to_string(ranks) + ")");
  const auto r = static_cast<std::size_t>(rank), p = static_cast<std::size_t>(ranks);
  const std::size_t base = n / p, extra = n % p;
  const std::size_t begin = r * base + (r < extra ? r : extra);
  return {begin, begin + base + (r < extra ? 1 : 0)};
}

void check_debug_failure_option() {
  const char* value = std::getenv("SMCTUNE_DEBUG_FAIL_RANK");
  if (value == nullptr || *value == '\0') return;
  const char* end = value + std::strlen(value);
  long rank = -1;
  const auto [stop, error] = std::from_chars(value, end, rank);
  if (error != std::errc() || stop != end || rank < 0 || rank >= rank_count())
    throw StudyError(std::string("SMCTUNE_DEBUG_FAIL_RANK=") + value + ": rule an integer rank 0 <= R < N (N = " +
                     std::to_string(rank_count()) + ", the ranks of this run), got '" + value + "'");
}

namespace detail {

void throw_if_debug_failure(int rank) {
  const char* value = std::getenv("SMCTUNE_DEBUG_FAIL_RANK");
  if (value == nullptr || *value == '\0') return;
  char* end = nullptr;
  const long failing = std::strtol(value, &end, 10);
  if (*end == '\0' && failing == rank)
    throw std::runtime_error("injected failure on rank " + std::to_string(rank) + " (SMCTUNE_DEBUG_FAIL_RANK=" + value + ")");
}

}  // namespace detail
}  // namespace smctune
