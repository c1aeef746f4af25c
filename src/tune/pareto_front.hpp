#pragma once
// Two-objective front arithmetic for `smctune pareto` (both objectives minimised):
//
// - dominance: a dominates b iff a_1 <= b_1, a_2 <= b_2 and a != b.
// - non_dominated: the indices no other point dominates (copies of a front point all
//   stay), by one sort and scan, O(n log n).
// - hypervolume: pagmo's hypervolume of the points against a reference point r, after
//   dividing each objective by r_i, i.e. the dominated area of the reference box
//   [0, r_1] x [0, r_2] as a fraction of the box (in [0, 1]). Points not strictly inside
//   the box on both axes (f_i >= r_i) add nothing and are left out; an empty set has 0.
// - dominated_share(A, B): the fraction of A's points that some point of B dominates.
// - knee: the point of a front farthest from the straight line through its two extreme
//   points, in reference-normalised objectives (f_i / r_i); the first such point on ties;
//   with fewer than 3 points, the point with the least f_1/r_1 + f_2/r_2.
#include <array>
#include <cstddef>
#include <vector>

namespace smctune {

using ObjectivePair = std::array<double, 2>;

bool dominates(const ObjectivePair& a, const ObjectivePair& b);

/// Indices of the non-dominated points, ascending.
std::vector<std::size_t> non_dominated(const std::vector<ObjectivePair>& points);

/// Reference-box-normalised hypervolume in [0, 1] (see the header).
double normalised_hypervolume(const std::vector<ObjectivePair>& points, const ObjectivePair& reference);

/// Fraction of `of` dominated by some point of `by` (0 for an empty `of`).
double dominated_share(const std::vector<ObjectivePair>& of, const std::vector<ObjectivePair>& by);

/// Index into `front` of its knee (see the header); front must not be empty.
std::size_t knee_index(const std::vector<ObjectivePair>& front, const ObjectivePair& reference);

}  // namespace smctune
