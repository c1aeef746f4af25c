#pragma once
// Second-order Butterworth high-pass filter, discretised by the bilinear (Tustin)
// transform with the cut-off pre-warped, used for the chattering_hf_energy objective.
//
//   analogue prototype  H(s) = s^2 / (s^2 + sqrt(2) w_c s + w_c^2),  w_c = 2 pi f_c
//   K = tan(pi f_c Ts),  D = 1 + sqrt(2) K + K^2
//   y_n = b0 (x_n - 2 x_{n-1} + x_{n-2}) - a1 y_{n-1} - a2 y_{n-2}
//   b0 = 1 / D,  a1 = 2 (K^2 - 1) / D,  a2 = (1 - sqrt(2) K + K^2) / D
//
// Gain at frequency f: |H|^2 = W^4 / (1 + W^4), W = tan(pi f Ts) / K (exact for the
// digital filter: the bilinear map sends f to tan(pi f Ts)). Requires 0 < f_c < 1/(2 Ts);
// the caller validates that (MetricSettings::problem). `reset(x0)` puts the filter in
// the steady state of a constant input x0 (output 0), so a constant initial control
// contributes no energy. No allocation, no branches. The state has the lane type T
// (double, or a batch of one filter per lane); the coefficients are shared.
#include <cmath>
#include <numbers>

#include "util/lane_math.hpp"

namespace smctune {

template <class T>
class BasicButterworthHighPass {
 public:
  BasicButterworthHighPass() = default;
  BasicButterworthHighPass(double cutoff_hz, double Ts) {
    const double K = std::tan(std::numbers::pi * cutoff_hz * Ts);
    const double D = 1.0 + std::numbers::sqrt2 * K + K * K;
    b0_ = 1.0 / D;
    a1_ = 2.0 * (K * K - 1.0) / D;
    a2_ = (1.0 - std::numbers::sqrt2 * K + K * K) / D;
  }

  void reset(const T& x0) {
    x1_ = x2_ = x0;
    y1_ = y2_ = T(0.0);
  }

  /// The next output; the state advances only where `advance` holds (a finished lane
  /// of a batch keeps its filter as it was).
  template <class M = bool>
  T step(const T& x, const M& advance = true) {
    const T y = b0_ * (x - 2.0 * x1_ + x2_) - a1_ * y1_ - a2_ * y2_;
    assign_where(advance, x2_, x1_);
    assign_where(advance, x1_, x);
    assign_where(advance, y2_, y1_);
    assign_where(advance, y1_, y);
    return y;
  }

 private:
  double b0_ = 1.0, a1_ = 0.0, a2_ = 0.0;
  T x1_ = T(0.0), x2_ = T(0.0), y1_ = T(0.0), y2_ = T(0.0);
};
using ButterworthHighPass = BasicButterworthHighPass<double>;

}  // namespace smctune
