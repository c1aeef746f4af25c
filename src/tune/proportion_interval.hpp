#pragma once
// A 95 % confidence interval for a probability p estimated from k successes in n
// independent trials: Wilson's score interval (Wilson 1927), with z = 1.959964 (the 97.5 %
// normal quantile):
//
//   centre = (k + z^2/2) / (n + z^2),
//   half   = z / (n + z^2) * sqrt(k (n - k) / n + z^2 / 4),
//   [max(0, centre - half), min(1, centre + half)].
//
// Unlike the normal approximation it stays inside [0, 1] and is not empty at k = 0
// (upper ~ z^2 / (n + z^2): 3.7e-3 for n = 1000). Misuse (n = 0, k > n) throws.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace smctune {

struct ProportionInterval {
  double estimate = 0.0;  // k / n
  double lower = 0.0;
  double upper = 1.0;
};

inline ProportionInterval wilson_interval(std::size_t k, std::size_t n, double z = 1.959963984540054) {
  if (n == 0 || k > n) throw std::invalid_argument("wilson_interval: expected 0 <= k <= n, n > 0");
  const double nn = static_cast<double>(n), kk = static_cast<double>(k), z2 = z * z;
  const double centre = (kk + 0.5 * z2) / (nn + z2);
  const double half = z / (nn + z2) * std::sqrt(kk * (nn - kk) / nn + 0.25 * z2);
  return {kk / nn, std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace smctune
