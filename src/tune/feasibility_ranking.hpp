#pragma once
// Feasibility-first ranking of tuning candidates (Deb's rules), for the NLopt stages
// whose algorithm cannot take inequality constraints, and for choosing the run's best
// point whatever the stage:
//
//   1. any feasible candidate (total violation v = 0) beats any infeasible one;
//   2. two feasible candidates rank by cost J (lower first);
//   3. two infeasible candidates rank by total scaled violation v (lower first), then J.
//
// v = sum_i max(0, g_i) with g_i the requirement constraints scaled by their limits
// (src/evaluate/requirements.hpp). Such an algorithm minimises the scalar
//
//   phi = J / (1 + J)      if feasible      (J >= 0: phi in [0, 1))
//   phi = 1 + v            if infeasible    (phi > 1)
//
// a strictly increasing map of the order above for J >= 0 (the study costs are sums of
// non-negative terms), so the optimiser sees the same ranking as rules 1-3 except that
// ties in v among infeasible points are not broken by J. Negative J (toy costs) is
// clamped to 0 inside phi (order by J among feasible points is then lost below 0; the
// best point is still chosen with the exact rules).
namespace smctune {

struct RankedCandidate {
  double cost = 0.0;       // J, finite
  double violation = 0.0;  // v >= 0; 0 means feasible
};

/// true when a ranks strictly before b by rules 1-3.
bool ranks_before(const RankedCandidate& a, const RankedCandidate& b);

/// phi(a): the scalar handed to an optimiser without constraint support.
double feasibility_first_value(const RankedCandidate& a);

}  // namespace smctune
