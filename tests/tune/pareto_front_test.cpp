// Front arithmetic of `smctune pareto` (tune/pareto_front.hpp): the non-dominated filter
// against a brute-force all-pairs check on random sets with ties and copies; pagmo's
// normalised hypervolume against areas computed by hand; dominated shares; the knee.
#include <catch2/catch.hpp>

#include <random>

#include "tune/pareto_front.hpp"

using namespace smctune;

TEST_CASE("non_dominated equals the brute-force all-pairs filter on random sets with ties", "[pareto][front]") {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> coord(0, 12);  // integers: equal coordinates and copies happen
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<ObjectivePair> pts(static_cast<std::size_t>(1 + trial % 40));
    for (auto& p : pts) p = {static_cast<double>(coord(rng)), static_cast<double>(coord(rng))};
    std::vector<std::size_t> expected;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      bool dominated = false;
      for (std::size_t j = 0; j < pts.size(); ++j)
        dominated = dominated || (pts[j][0] <= pts[i][0] && pts[j][1] <= pts[i][1] &&
                                  (pts[j][0] < pts[i][0] || pts[j][1] < pts[i][1]));
      if (!dominated) expected.push_back(i);
    }
    INFO("trial " << trial);
    CHECK(non_dominated(pts) == expected);
  }
  CHECK(non_dominated({}).empty());
  CHECK(non_dominated({{1, 1}, {1, 1}}) == std::vector<std::size_t>{0, 1});  // copies both stay
}

TEST_CASE("the normalised hypervolume equals hand-computed areas", "[pareto][front]") {
  const ObjectivePair ref{4.0, 2.0};  // box area 8
  // One point (1, 1): dominated rectangle [1, 4] x [1, 2] = 3, i.e. 3/8.
  CHECK(normalised_hypervolume({{1.0, 1.0}}, ref) == Approx(3.0 / 8.0).epsilon(1e-14));
  // Staircase (1, 1.5), (2, 1), (3, 0.5): 3 x 0.5 + 2 x 0.5 + 1 x 0.5 = 3, i.e. 3/8.
  CHECK(normalised_hypervolume({{1.0, 1.5}, {2.0, 1.0}, {3.0, 0.5}}, ref) == Approx(3.0 / 8.0).epsilon(1e-14));
  // A dominated point and a copy change nothing; a point outside the box adds nothing.
  CHECK(normalised_hypervolume({{1.0, 1.5}, {2.0, 1.0}, {3.0, 0.5}, {2.5, 1.2}, {2.0, 1.0}, {5.0, 0.1}}, ref) ==
        Approx(3.0 / 8.0).epsilon(1e-14));
  // The origin dominates the whole box; nothing inside it dominates nothing.
  CHECK(normalised_hypervolume({{0.0, 0.0}}, ref) == Approx(1.0));
  CHECK(normalised_hypervolume({}, ref) == 0.0);
  CHECK(normalised_hypervolume({{4.0, 0.0}}, ref) == 0.0);  // on the box's edge: no area
  // Two overlapping rectangles: (0, 1) -> 4 x 1 = 4; (2, 0) -> 2 x 2 = 4; overlap 2 x 1 = 2: 6/8.
  CHECK(normalised_hypervolume({{0.0, 1.0}, {2.0, 0.0}}, ref) == Approx(6.0 / 8.0).epsilon(1e-14));
}

TEST_CASE("dominated shares and the knee of a front", "[pareto][front]") {
  const std::vector<ObjectivePair> a = {{1, 3}, {2, 2}, {3, 1}};
  const std::vector<ObjectivePair> b = {{1, 2.5}, {2.5, 2.5}, {4, 4}};
  CHECK(dominated_share(a, b) == Approx(1.0 / 3.0));  // (1, 3) by (1, 2.5)
  CHECK(dominated_share(b, a) == Approx(2.0 / 3.0));  // (2.5, 2.5) and (4, 4) by (2, 2)
  CHECK(dominated_share({}, a) == 0.0);
  // A convex front: the knee is the point farthest below the chord of its extremes.
  const std::vector<ObjectivePair> front = {{0.0, 1.0}, {0.1, 0.5}, {0.2, 0.3}, {0.6, 0.1}, {1.0, 0.0}};
  // Distances to the line x + y = 1 (unit reference): 0, 0.4, 0.5, 0.3, 0 (x sqrt(1/2)).
  CHECK(knee_index(front, {1.0, 1.0}) == 2);
  CHECK(knee_index({{0.5, 0.5}}, {1.0, 1.0}) == 0);
}
