// Feasibility-first ranking against brute force: random (cost, violation) pairs sorted
// by ranks_before agree with an independent statement of the rules (feasible group
// first by cost, then the infeasible group by violation, then cost), and the scalar
// handed to unconstrained optimisers orders them the same way.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "tune/feasibility_ranking.hpp"

using namespace smctune;

TEST_CASE("feasibility-first ordering equals brute force on random pairs", "[tune][feasibility]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> cost(0.0, 5.0), violation(0.0, 2.0);
  std::bernoulli_distribution feasible(0.4), tie(0.1);
  for (int round = 0; round < 50; ++round) {
    std::vector<RankedCandidate> c(40);
    for (auto& x : c) {
      x.cost = tie(rng) ? 1.0 : cost(rng);
      x.violation = feasible(rng) ? 0.0 : (tie(rng) ? 0.5 : violation(rng));
    }
    // Brute force: every pair, rules written out independently.
    for (const auto& a : c)
      for (const auto& b : c) {
        bool expected;
        if (a.violation == 0.0 && b.violation > 0.0) expected = true;
        else if (a.violation > 0.0 && b.violation == 0.0) expected = false;
        else if (a.violation == 0.0) expected = a.cost < b.cost;
        else expected = a.violation < b.violation || (a.violation == b.violation && a.cost < b.cost);
        CHECK(ranks_before(a, b) == expected);
        // The scalar agrees wherever the rules decide without the infeasible cost tie-break.
        if (!(a.violation > 0.0 && a.violation == b.violation)) {
          CHECK((feasibility_first_value(a) < feasibility_first_value(b)) == expected);
        }
      }
    // Sorting by the rule puts every feasible candidate first, the best one at the front.
    std::vector<RankedCandidate> sorted = c;
    std::stable_sort(sorted.begin(), sorted.end(), ranks_before);
    const auto first_infeasible =
        std::find_if(sorted.begin(), sorted.end(), [](const RankedCandidate& x) { return x.violation > 0.0; });
    CHECK(std::all_of(first_infeasible, sorted.end(), [](const RankedCandidate& x) { return x.violation > 0.0; }));
    CHECK(std::is_sorted(sorted.begin(), first_infeasible,
                         [](const RankedCandidate& x, const RankedCandidate& y) { return x.cost < y.cost; }));
  }
  // Any feasible point, however costly, beats any infeasible one, however cheap.
  CHECK(feasibility_first_value({1e12, 0.0}) < feasibility_first_value({0.0, 1e-12}));
}
