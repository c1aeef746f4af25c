// evaluate/rank_distribution.hpp and evaluate/byte_wire.hpp in one process: guided
// chunks are the ceiling of a quarter of a fair share (checked against its defining
// inequalities); home blocks tile the units in rank order; the ledger hands one rank
// every unit once, in order, within the guided bound on the number of claims; ranks
// claiming in turn keep their home blocks, a rank done first takes the back of the
// fullest; a worker's first chunks are granted when the ledger is built, as the worker
// computes them, and never handed out again; threads claiming at once get every unit
// once (counted unit by unit);
// messages round-trip and a malformed one is refused; without mpirun there is one rank
// and an exchange is a call of local, whose claims cover the request's units.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <thread>
#include <vector>

#include "evaluate/byte_wire.hpp"
#include "evaluate/evaluator.hpp"
#include "evaluate/rank_distribution.hpp"

using namespace smctune;

TEST_CASE("guided_chunk: a quarter of a fair share of what is left, single units at the end", "[ranks]") {
  CHECK(guided_chunk(0, 4) == 0);
  CHECK(guided_chunk(5, 0) == guided_chunk(5, 1));
  for (std::size_t claimants : {1u, 2u, 3u, 8u, 64u})
    for (std::size_t remaining = 1; remaining <= 3000; ++remaining) {
      INFO("remaining " << remaining << ", claimants " << claimants);
      const std::size_t c = guided_chunk(remaining, claimants);
      CHECK(c >= 1);
      CHECK(c <= remaining);
      // 4 claimants c >= remaining and 4 claimants (c - 1) < remaining: the ceiling.
      CHECK(4 * claimants * c >= remaining);
      CHECK(4 * claimants * (c - 1) < remaining);
      if (remaining <= 4 * claimants) CHECK(c == 1);
    }
}

TEST_CASE("block_of tiles the units in rank order, balanced", "[ranks]") {
  for (std::size_t n : {0u, 1u, 2u, 3u, 7u, 64u, 1000u})
    for (int ranks = 1; ranks <= 9; ++ranks) {
      INFO("n " << n << ", ranks " << ranks);
      // Independent count: deal units to ranks 0, 1, ..., ranks - 1, 0, 1, ...
      std::vector<std::size_t> dealt(static_cast<std::size_t>(ranks), 0);
      for (std::size_t i = 0; i < n; ++i) ++dealt[i % static_cast<std::size_t>(ranks)];
      std::size_t next = 0;
      for (int r = 0; r < ranks; ++r) {
        const UnitRange b = block_of(n, r, ranks);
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

TEST_CASE("UnitLedger: one rank gets every unit once, in order, in O(C log(U / C)) claims", "[ranks]") {
  for (std::size_t total : {0u, 1u, 7u, 96u, 1000u, 100000u})
    for (std::size_t threads : {1u, 2u, 3u, 16u}) {
      INFO("total " << total << ", threads " << threads);
      UnitLedger ledger(total, 1);
      std::size_t next = 0, claims = 0;
      for (UnitRange r = ledger.take(0, threads); !r.empty(); r = ledger.take(0, threads)) {
        CHECK(r.begin == next);  // contiguous, no gap, no overlap
        next = r.end;
        ++claims;
      }
      CHECK(next == total);
      CHECK(ledger.take(0, threads).empty());  // and stays empty
      // Each claim leaves at most (1 - 1/(4C)) of the rest until 4C are left, then single units.
      const double c = static_cast<double>(4 * threads);
      const double bound =
          total > 4 * threads ? c * (std::log(static_cast<double>(total) / c) + 1.0) + 1.0 : static_cast<double>(total);
      CHECK(static_cast<double>(claims) <= bound);
    }
  UnitLedger closed(10, 1);
  CHECK(closed.take(0, 1).size() == 3);  // ceil(10 / 4)
  closed.close();
  CHECK(closed.take(0, 1).empty());
  CHECK_THROWS_AS(closed.take(1, 1), std::invalid_argument);
}

TEST_CASE("UnitLedger: equal ranks keep their home blocks, a rank done early takes the back of the fullest", "[ranks]") {
  // Ranks claiming in turn (the same speed): each gets exactly its own block.
  for (int ranks : {2, 3, 5}) {
    UnitLedger ledger(97, ranks);
    std::vector<std::vector<std::size_t>> got(static_cast<std::size_t>(ranks));
    for (bool any = true; any;) {
      any = false;
      for (int r = 0; r < ranks; ++r) {
        const UnitRange chunk = ledger.take(r, 1);
        for (std::size_t u = chunk.begin; u < chunk.end; ++u) got[static_cast<std::size_t>(r)].push_back(u);
        any = any || !chunk.empty();
      }
    }
    for (int r = 0; r < ranks; ++r) {
      const UnitRange home = block_of(97, r, ranks);
      std::vector<std::size_t> expected;
      for (std::size_t u = home.begin; u < home.end; ++u) expected.push_back(u);
      CHECK(got[static_cast<std::size_t>(r)] == expected);
    }
  }
  // Rank 1 never claims beyond its first chunk (a stalled rank): rank 0 runs its block,
  // then the rest of rank 1's, from the back, in shrinking chunks.
  UnitLedger ledger(40, 2, 1);  // rank 1 holds [20, 25)
  std::vector<int> seen(40, 0);
  for (std::size_t u = 20; u < 25; ++u) ++seen[u];
  std::vector<UnitRange> chunks;
  for (UnitRange r = ledger.take(0, 1); !r.empty(); r = ledger.take(0, 1)) {
    chunks.push_back(r);
    for (std::size_t u = r.begin; u < r.end; ++u) ++seen[u];
  }
  CHECK(std::count(seen.begin(), seen.end(), 1) == 40);
  const auto first_steal = std::find_if(chunks.begin(), chunks.end(), [](const UnitRange& r) { return r.begin >= 20; });
  REQUIRE(first_steal != chunks.end());
  CHECK(first_steal->end == 40);  // the back of rank 1's block
  CHECK(first_steal->size() == 4);  // guided: a quarter of the 15 left, rounded up
  // Rank 2 of 3 done first takes from the fullest block that its rank has begun.
  UnitLedger three(30, 3);  // homes [0,10) [10,20) [20,30), none begun
  CHECK(three.take(0, 1).size() == 3);  // rank 0 has 7 left
  for (std::size_t expected : {3u, 2u, 2u, 1u, 1u, 1u}) CHECK(three.take(2, 1).size() == expected);  // 10 = 3+2+2+1+1+1
  UnitRange steal = three.take(2, 1);  // rank 2's home is empty; rank 1 (10 left) has not begun
  CHECK(steal.begin == 8);  // so from the back of rank 0's 7: ceil(7 / 4) = 2
  CHECK(steal.end == 10);
  CHECK(three.take(1, 1).size() == 3);  // rank 1 begins: 7 left
  steal = three.take(2, 1);
  CHECK(steal.begin == 18);  // rank 1 has 7 left, rank 0 5: the back of rank 1's
  CHECK(steal.end == 20);
  // A worker with nothing of its own does not take the one unit of a rank 0 that has
  // not begun (it is about to); once rank 0 has begun, it may.
  UnitLedger one(1, 2, 1);
  CHECK(one.take(1, 1).empty());
  CHECK(one.take(0, 1).size() == 1);
}

TEST_CASE("UnitLedger: a worker's first chunks are granted at construction, as it computes them", "[ranks]") {
  for (std::size_t threads : {1u, 2u, 4u})
    for (int ranks : {2, 3}) {
      INFO("threads " << threads << ", ranks " << ranks);
      UnitLedger ledger(101, ranks, threads);
      std::vector<int> seen(101, 0);
      // Rank 0's first claims start at its home block's front: nothing of it is pre-granted.
      const UnitRange zero = ledger.take(0, threads);
      CHECK(zero.begin == 0);
      for (std::size_t u = zero.begin; u < zero.end; ++u) ++seen[u];
      for (int r = 1; r < ranks; ++r) {
        const std::vector<UnitRange> first = UnitLedger::first_chunks(101, r, ranks, threads);
        REQUIRE(first.size() == threads);  // each of a rank's threads starts without a message
        CHECK(first.front().begin == block_of(101, r, ranks).begin);
        for (std::size_t t = 0; t < first.size(); ++t) {
          if (t > 0) CHECK(first[t].begin == first[t - 1].end);
          CHECK(first[t].size() == guided_chunk(block_of(101, r, ranks).end - first[t].begin, threads));
          for (std::size_t u = first[t].begin; u < first[t].end; ++u) ++seen[u];
        }
      }
      // Whatever anyone claims next is neither rank 0's first chunk nor a pre-granted one.
      for (bool any = true; any;) {
        any = false;
        for (int r = 0; r < ranks; ++r) {
          const UnitRange chunk = ledger.take(r, threads);
          for (std::size_t u = chunk.begin; u < chunk.end; ++u) ++seen[u];
          any = any || !chunk.empty();
        }
      }
      CHECK(std::count(seen.begin(), seen.end(), 1) == 101);
    }
  CHECK(UnitLedger::first_chunks(3, 1, 2, 4).size() == 1);  // a home of one unit: one chunk, not four
  CHECK(UnitLedger::first_chunks(1, 1, 2, 4).empty());      // an empty home: none
}

TEST_CASE("UnitLedger: ranks claiming at once from threads get every unit exactly once", "[ranks]") {
  UnitLedger ledger(20000, 4);
  std::vector<std::vector<UnitRange>> got(8);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 8; ++t)
    threads.emplace_back([&, t] {
      LedgerClaims claims(ledger, static_cast<int>(t % 4), 2);  // 4 ranks x 2 threads
      for (UnitRange r = claims.claim(); !r.empty(); r = claims.claim()) got[t].push_back(r);
    });
  for (std::thread& t : threads) t.join();
  std::vector<int> seen(20000, 0);
  for (const auto& ranges : got)
    for (const UnitRange& r : ranges)
      for (std::size_t u = r.begin; u < r.end; ++u) ++seen[u];
  CHECK(std::count(seen.begin(), seen.end(), 1) == 20000);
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
  std::size_t claimed = 0;
  const auto with_claims = exchange_with_claims('M', "payload", 37, [&](UnitClaims& claims) {
    for (UnitRange r = claims.claim(); !r.empty(); r = claims.claim()) claimed += r.size();
    return std::string("claimed");
  });
  REQUIRE(with_claims.size() == 1);
  CHECK(with_claims[0] == "claimed");
  CHECK(claimed == 37);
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
  // The claim failure: refused the same way; with 0, thrown at the second claim only.
  ::setenv("SMCTUNE_DEBUG_FAIL_CLAIM", "1", 1);
  CHECK_THROWS_WITH(check_debug_failure_option(), Catch::Contains("SMCTUNE_DEBUG_FAIL_CLAIM=1: rule an integer rank"));
  ::setenv("SMCTUNE_DEBUG_FAIL_CLAIM", "0", 1);
  CHECK_NOTHROW(check_debug_failure_option());
  CHECK_NOTHROW(detail::throw_if_debug_claim_failure(0, 0));
  CHECK_THROWS_WITH(detail::throw_if_debug_claim_failure(0, 1), Catch::Contains("injected failure in a claim on rank 0"));
  CHECK_NOTHROW(detail::throw_if_debug_claim_failure(0, 2));
  CHECK_NOTHROW(detail::throw_if_debug_claim_failure(1, 1));
  ::unsetenv("SMCTUNE_DEBUG_FAIL_CLAIM");
  CHECK_NOTHROW(detail::throw_if_debug_claim_failure(0, 1));
}
