#pragma once
// A 95 % confidence interval for the mean of R independent repeats (e.g. the best cost
// of R search seeds on one problem): Student's t interval,
//
//   mean = (1/R) sum v_r,   s^2 = 1/(R - 1) sum (v_r - mean)^2,
//   [mean - t s / sqrt(R), mean + t s / sqrt(R)],   t = t_{0.975, R - 1}
//
// (t from Boost.Math's Student's t quantile: 12.706 for R = 2, 2.776 for R = 5). It
// assumes roughly normal repeats; with R = 1 the interval is the single value (no
// spread to estimate: `lower == upper`, `spread_known` false). Two methods are told apart
// only where their intervals do not overlap (compare_intervals): an overlap says
// nothing either way, which is the honest answer of few repeats. Misuse (no values, a
// non-finite value) throws std::invalid_argument.
#include <cstddef>
#include <string_view>
#include <vector>

namespace smctune {

struct MeanInterval {
  std::size_t repeats = 0;
  double mean = 0.0;
  double standard_deviation = 0.0;  // sample (R - 1) standard deviation; 0 for R = 1
  double lower = 0.0;               // 95 % interval of the mean
  double upper = 0.0;
  bool spread_known = false;        // R >= 2
};

MeanInterval mean_interval(const std::vector<double>& values, double level = 0.95);

/// How a compares with b: `better` when a's interval lies wholly on the better side of
/// b's (above it when higher is better), `worse` for the mirror case, else `overlapping`
/// (also when either spread is unknown: one repeat proves no difference).
enum class IntervalOrder { better, worse, overlapping };

IntervalOrder compare_intervals(const MeanInterval& a, const MeanInterval& b, bool higher_is_better);

std::string_view to_string(IntervalOrder order);  // "better" | "worse" | "overlapping"

}  // namespace smctune
