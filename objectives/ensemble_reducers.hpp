#pragma once
// Reducers of one objective over a scenario set (x_1..x_N, N >= 1, in scenario order).
// Sums run in index order, so results do not depend on how the values were computed.
//
//   mean              (1/N) sum x_i
//   max               max x_i (worst case)
//   percentile(q)     q in (0, 100]: linear interpolation between order statistics
//                     (x_(1) <= ... <= x_(N)): h = (N - 1) q / 100,
//                     P = x_(floor h + 1) + (h - floor h)(x_(floor h + 2) - x_(floor h + 1))
//                     (NumPy's default, "type 7"); q = 100 gives the max.
//   cvar(alpha)       alpha in (0, 1): conditional value at risk, the mean of the worst
//                     (1 - alpha) fraction of the scenarios, the boundary scenario
//                     weighted fractionally (Rockafellar-Uryasev):
//                     CVaR = VaR + sum_i max(x_i - VaR, 0) / ((1 - alpha) N),
//                     VaR = x_(ceil(alpha N)) (at least x_(1)).  mean <= CVaR <= max.
//   success rate      (N - failures) / N
//
// Misuse (empty input, q or alpha outside its range) throws std::invalid_argument; the
// study parser refuses such input earlier with file and line.
#include <span>
#include <string>
#include <vector>

namespace smctune {

enum class AggregateKind { mean, max, percentile, cvar };

struct Aggregate {
  AggregateKind kind = AggregateKind::mean;
  double parameter = 0.0;  // percentile: q in (0, 100]; cvar: alpha in (0, 1)
};

std::string to_string(const Aggregate& aggregate);  // "mean", "max", "p90", "cvar0.9"

double mean_of(std::span<const double> values);
double max_of(std::span<const double> values);
/// `scratch` is reused storage for the sorted copy (no allocation once it is large enough).
double percentile_of(std::span<const double> values, double q, std::vector<double>& scratch);
double cvar_of(std::span<const double> values, double alpha, std::vector<double>& scratch);
double success_rate(std::size_t failures, std::size_t count);

double aggregate(std::span<const double> values, const Aggregate& how, std::vector<double>& scratch);

}  // namespace smctune
