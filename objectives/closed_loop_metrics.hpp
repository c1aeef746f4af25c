#pragma once
// The closed-loop metrics `smctune simulate` reports, accumulated sample by sample
// (streaming, no trajectory stored). Definitions (samples t_n = n Ts, n = 0..N):
//
//   settling_time_x1   first t_n after which |x1| stays <= 0.02 |x1(0)| to the end
//                      (last exit from the 2 % band); = horizon if never settled.
//                      If x1(0) = 0 the band is 1e-3 rad.
//   settling_time_x3   the same with the absolute band |x3| <= 0.01 m.
//   overshoot_x1       max over n of -sgn(x1(0)) x1_n / |x1(0)|, floored at 0
//                      (excursion past 0 on the side opposite x1(0), fraction of |x1(0)|).
//   chattering_tv      total variation sum_n |u_n - u_{n-1}|  (units of u)
//   chattering_energy  sum_n (u_n - u_{n-1})^2 / Ts            (u^2/s)
//   effort             int u^2 dt = sum_n u_n^2 Ts (u zero-order held)  (u^2 s)
//   max_abs_u          max_n |u_n|
//   reaching_time_s1   first t_n with |s1| < 1e-2; = horizon if never.
//   observer_rms_error sqrt(mean (d - d_hat)^2) over t_n >= observer_window_start
//                      (default: second half of the horizon); reported only where an
//                      observer runs.
#include <algorithm>
#include <cmath>

#include "objectives/sample.hpp"

namespace smctune {

struct ClosedLoopMetrics {
  double settling_time_x1 = 0.0;
  double settling_time_x3 = 0.0;
  double overshoot_x1 = 0.0;
  double chattering_tv = 0.0;
  double chattering_energy = 0.0;
  double effort = 0.0;
  double max_abs_u = 0.0;
  double reaching_time_s1 = 0.0;
  double observer_rms_error = 0.0;
};

class ClosedLoopMetricsAccumulator {
 public:
  static constexpr double x1_band_fraction = 0.02;
  static constexpr double x1_band_if_zero = 1e-3;  // rad
  static constexpr double x3_band = 0.01;          // m
  static constexpr double s1_reached = 1e-2;

  ClosedLoopMetricsAccumulator(double x1_0, double Ts, double observer_window_start)
      : Ts_(Ts),
        x1_0_(x1_0),
        x1_band_(x1_0 != 0.0 ? x1_band_fraction * std::abs(x1_0) : x1_band_if_zero),
        overshoot_sign_(x1_0 > 0.0 ? -1.0 : 1.0),
        overshoot_scale_(x1_0 != 0.0 ? 1.0 / std::abs(x1_0) : 1.0),
        observer_window_start_(observer_window_start) {}

  void add(const Sample& s) {
    if (std::abs(s.x[0]) > x1_band_) x1_settled_from_ = -1.0;
    else if (x1_settled_from_ < 0.0) x1_settled_from_ = s.t;
    if (std::abs(s.x[2]) > x3_band) x3_settled_from_ = -1.0;
    else if (x3_settled_from_ < 0.0) x3_settled_from_ = s.t;
    m_.overshoot_x1 = std::max(m_.overshoot_x1, overshoot_sign_ * s.x[0] * overshoot_scale_);
    if (has_previous_u_) {
      const double du = s.u - previous_u_;
      m_.chattering_tv += std::abs(du);
      du_sq_ += du * du;
    }
    previous_u_ = s.u;
    has_previous_u_ = true;
    u_sq_ += s.u * s.u;
    m_.max_abs_u = std::max(m_.max_abs_u, std::abs(s.u));
    if (reached_at_ < 0.0 && std::abs(s.s1) < s1_reached) reached_at_ = s.t;
    if (s.t >= observer_window_start_) {
      const double e = s.d - s.d_hat;
      obs_sq_ += e * e;
      ++obs_count_;
    }
  }

  /// Metrics of the run that ended at `t_end`; `horizon` replaces "never".
  ClosedLoopMetrics finish(double horizon) const {
    ClosedLoopMetrics m = m_;
    m.settling_time_x1 = x1_settled_from_ >= 0.0 ? x1_settled_from_ : horizon;
    m.settling_time_x3 = x3_settled_from_ >= 0.0 ? x3_settled_from_ : horizon;
    m.chattering_energy = du_sq_ / Ts_;
    m.effort = u_sq_ * Ts_;
    m.reaching_time_s1 = reached_at_ >= 0.0 ? reached_at_ : horizon;
    m.observer_rms_error = obs_count_ > 0 ? std::sqrt(obs_sq_ / static_cast<double>(obs_count_)) : 0.0;
    return m;
  }

  double x1_initial() const { return x1_0_; }

 private:
  double Ts_;
  double x1_0_;
  double x1_band_;
  double overshoot_sign_;
  double overshoot_scale_;
  double observer_window_start_;
  ClosedLoopMetrics m_{};
  double x1_settled_from_ = -1.0;
  double x3_settled_from_ = -1.0;
  double previous_u_ = 0.0;
  bool has_previous_u_ = false;
  double du_sq_ = 0.0;
  double u_sq_ = 0.0;
  double reached_at_ = -1.0;
  double obs_sq_ = 0.0;
  long obs_count_ = 0;
};

}  // namespace smctune
