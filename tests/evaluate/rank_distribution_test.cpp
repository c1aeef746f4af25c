// evaluate/rank_distribution.hpp and evaluate/byte_wire.hpp in one process: the blocks
// of block_of() tile [0, n) in rank order with sizes differing by at most one (checked
// against a count by dealing the scenarios out one by one); messages round-trip and a
// malformed one is refused; without mpirun there is one rank and an exchange is a call.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <vector>

#include "evaluate/byte_wire.hpp"
#include "evaluate/evaluator.hpp"
#include "evaluate/rank_distribution.hpp"

using namespace smctune;

TEST_CASE("block_of tiles the scenarios in rank order, balanced", "[ranks]") {
  for (std::size_t n : {0u, 1u, 2u, 3u, 7u, 64u, 1000u})
    for (int ranks = 1; ranks <= 9; ++ranks) {
      INFO("n " << n << ", ranks " << ranks);
      // Independent count: deal scenarios to ranks 0, 1, ..., ranks - 1, 0, 1, ...
      std::vector<std::size_t> dealt(static_cast<std::size_t>(ranks), 0);
      for (std::size_t i = 0; i < n; ++i) ++dealt[i % static_cast<std::size_t>(ranks)];
      std::size_t next = 0;
      for (int r = 0; r < ranks; ++r) {
        const ScenarioBlock b = block_of(n, r, ranks);
        CHECK(b.begin == next);
        CHECK(b.size() == dealt[static_cast<std::size_t>(r)]);
        next = b.end;
      }
      CHECK(next == n);
    }
  CHECK_THROWS_AS(block_of(4, 2, 2), std::invalid_argument);
  CHECK_THROWS_AS(block_of(4, -1, 2), std::invalid_argument);
  CHECK_THROWS_AS(block_of(4, 0, 0), std::invalid_argument);
}

TEST_CASE("rank messages round-trip, truncated or overlong ones are refused", "[ranks]") {
  ControllerSpec c;
  c.gains.k2 = 7.25;
  c.zdot = ZdotMode::exact;
  std::vector<ScenarioOutcome> slots(3);
  slots[1].values[4] = -2.5;
  slots[2].status = SimulationStatus::fell;
  ByteWriter w;
  w.put<std::uint64_t>(42);
  w.put(c);
  w.put_vector(slots);
  w.put_vector(std::vector<double>{});
  const std::string bytes = w.take();

  ByteReader r(bytes);
  CHECK(r.get<std::uint64_t>() == 42);
  const auto c2 = r.get<ControllerSpec>();
  CHECK(c2.gains.k2 == 7.25);
  CHECK(c2.zdot == ZdotMode::exact);
  const auto slots2 = r.get_vector<ScenarioOutcome>();
  REQUIRE(slots2.size() == 3);
  CHECK(slots2[1].values[4] == -2.5);
  CHECK(slots2[2].status == SimulationStatus::fell);
  CHECK(r.get_vector<double>().empty());
  CHECK_NOTHROW(r.finish());

  ByteReader truncated(std::string_view(bytes).substr(0, bytes.size() - 20));
  truncated.get<std::uint64_t>();
  truncated.get<ControllerSpec>();
  CHECK_THROWS_WITH(truncated.get_vector<ScenarioOutcome>(), Catch::Contains("exceeds the message"));
  ByteReader unread(bytes);
  unread.get<std::uint64_t>();
  CHECK_THROWS_WITH(unread.finish(), Catch::Contains("left unread"));
}

TEST_CASE("without mpirun: one rank, an exchange is a call of local", "[ranks]") {
  CHECK(rank_count() == 1);
  CHECK(this_rank() == 0);
  const auto replies = exchange_with_ranks('E', "payload", [] { return std::string("mine"); });
  REQUIRE(replies.size() == 1);
  CHECK(replies[0] == "mine");
  ::setenv("SMCTUNE_DEBUG_FAIL_RANK", "0", 1);
  CHECK_THROWS_WITH(exchange_with_ranks('E', "", [] { return std::string(); }),
                    Catch::Contains("injected failure on rank 0"));
  ::setenv("SMCTUNE_DEBUG_FAIL_RANK", "1", 1);
  CHECK_NOTHROW(exchange_with_ranks('E', "", [] { return std::string(); }));
  // ... but a value that names no rank of the run is refused by the check main makes.
  for (const char* bad : {"1", "-1", "x", "0x", "99999999999999999999"}) {
    ::setenv("SMCTUNE_DEBUG_FAIL_RANK", bad, 1);
    CHECK_THROWS_WITH(check_debug_failure_option(), Catch::Contains("rule an integer rank 0 <= R < N (N = 1"));
  }
  ::setenv("SMCTUNE_DEBUG_FAIL_RANK", "0", 1);
  CHECK_NOTHROW(check_debug_failure_option());
  ::unsetenv("SMCTUNE_DEBUG_FAIL_RANK");
  CHECK_NOTHROW(check_debug_failure_option());
}
