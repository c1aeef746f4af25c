#include "tune/feasibility_ranking.hpp"

#include <algorithm>

namespace smctune {

bool ranks_before(const RankedCandidate& a, const RankedCandidate& b) {
  const bool fa = a.violation <= 0.0, fb = b.violation <= 0.0;
  if (fa != fb) return fa;
  if (fa) return a.cost < b.cost;
  if (a.violation != b.violation) return a.violation < b.violation;
  return a.cost < b.cost;
}

double feasibility_first_value(const RankedCandidate& a) {
  if (a.violation <= 0.0) {
    const double j = std::max(a.cost, 0.0);
    return j / (1.0 + j);
  }
  return 1.0 + a.violation;
}

}  // namespace smctune
