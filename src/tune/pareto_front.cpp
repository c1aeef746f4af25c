#include "tune/pareto_front.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <pagmo/utils/hypervolume.hpp>

namespace smctune {

bool dominates(const ObjectivePair& a, const ObjectivePair& b) {
  return a[0] <= b[0] && a[1] <= b[1] && (a[0] < b[0] || a[1] < b[1]);
}

std::vector<std::size_t> non_dominated(const std::vector<ObjectivePair>& points) {
  // Sorted by (f1, f2): within a group of equal f1 the least f2 comes first. A point is
  // non-dominated iff its f2 equals its group's least f2 and that is below every f2 of a
  // smaller f1 (else the group's first point, or an earlier group's, dominates it).
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  std::vector<std::size_t> front;
  double least_before = INFINITY;
  for (std::size_t k = 0; k < order.size();) {
    std::size_t end = k;
    while (end < order.size() && points[order[end]][0] == points[order[k]][0]) ++end;
    const double group_least = points[order[k]][1];
    if (group_least < least_before)
      for (std::size_t m = k; m < end && points[order[m]][1] == group_least; ++m) front.push_back(order[m]);
    least_before = std::min(least_before, group_least);
    k = end;
  }
  std::sort(front.begin(), front.end());
  return front;
}

double normalised_hypervolume(const std::vector<ObjectivePair>& points, const ObjectivePair& reference) {
  std::vector<pagmo::vector_double> inside;
  for (const auto& p : points) {
    if (!(p[0] < reference[0] && p[1] < reference[1])) continue;
    inside.push_back({p[0] / reference[0], p[1] / reference[1]});
  }
  if (inside.empty()) return 0.0;
  const pagmo::hypervolume hv(inside, true);
  return hv.compute({1.0, 1.0});
}

double dominated_share(const std::vector<ObjectivePair>& of, const std::vector<ObjectivePair>& by) {
  if (of.empty()) return 0.0;
  std::size_t dominated = 0;
  for (const auto& a : of)
    if (std::any_of(by.begin(), by.end(), [&](const ObjectivePair& b) { return dominates(b, a); })) ++dominated;
  return static_cast<double>(dominated) / static_cast<double>(of.size());
}

std::size_t knee_index(const std::vector<ObjectivePair>& front, const ObjectivePair& reference) {
  if (front.empty()) throw std::invalid_argument("knee_index: empty front");
  std::vector<ObjectivePair> f(front.size());
  for (std::size_t i = 0; i < front.size(); ++i) f[i] = {front[i][0] / reference[0], front[i][1] / reference[1]};
  std::size_t best = 0;
  if (f.size() < 3) {
    for (std::size_t i = 1; i < f.size(); ++i)
      if (f[i][0] + f[i][1] < f[best][0] + f[best][1]) best = i;
    return best;
  }
  // Extremes: least f1 and least f2.
  std::size_t a = 0, b = 0;
  for (std::size_t i = 1; i < f.size(); ++i) {
    if (f[i] < f[a]) a = i;
    if (f[i][1] < f[b][1] || (f[i][1] == f[b][1] && f[i][0] < f[b][0])) b = i;
  }
  const double dx = f[b][0] - f[a][0], dy = f[b][1] - f[a][1];
  const double length = std::hypot(dx, dy);
  double farthest = -1.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    // Distance to the line a-b (towards the origin counts; points above it are not knees).
    const double cross = length > 0.0 ? (dx * (f[i][1] - f[a][1]) - dy * (f[i][0] - f[a][0])) / length : 0.0;
    const double d = -cross;  // > 0 on the origin's side of a -> b (a at the top left)
    if (d > farthest) {
      farthest = d;
      best = i;
    }
  }
  return best;
}

}  // namespace smctune
