#pragma once
// The per-trajectory objectives of one closed-loop run, accumulated sample by sample
// (streaming: no trajectory stored, no allocation, no virtual call per sample).
// Samples t_n (n = 0..N, normally t_n = n Ts) as defined in objectives/sample.hpp;
// T = the horizon; "never" values are T. Settings (bands, windows, cut-off) come from
// MetricSettings. The catalogue of names, units and failure penalties is
// objectives/objective_catalog.hpp.
//
//   settling_time_xi    (s) first t_n after which |x_i| stays within band_i to the end
//                       of the run (last entry into the band); T if outside at the end.
//                       band_i relative (fraction |x_i(0)|) or absolute (MetricSettings).
//   overshoot_x1        (rad) max(0, max_n -sgn(x1(0)) x1_n): the excursion past 0 on
//                       the side opposite x1(0), an absolute angle (not a fraction of
//                       |x1(0)|); if x1(0) = 0 it is max_n |x1_n|.
//   overshoot_x3        (m) the cart's likewise: max(0, max_n -sgn(x3(0)) x3_n), or
//                       max_n |x3_n| if x3(0) = 0.
//   final_abs_x1        (rad) |x1| at the last sample (t_N = T for a completed run).
//   final_abs_x3        (m) |x3| at the last sample: where the cart is left.
//   peak_abs_x3         (m) max_n |x3_n|: the track length the run needs on one side.
//   peak_abs_x4         (m/s) max_n |x4_n|: the cart's top speed.
//   rise_time_x1        (s) t(first |x1| <= rise_to |x1(0)|) - t(first |x1| <= rise_from
//                       |x1(0)|) (default 90 % -> 10 %); T if either never; 0 if x1(0) = 0.
//   ise_xi, iae_xi, itae_xi  int x_i^2 dt, int |x_i| dt, int t |x_i| dt over [0, t_end],
//                       trapezoidal rule on the samples (i = 1: rad^2 s, rad s, rad s^2;
//                       i = 3: m^2 s, m s, m s^2).
//   effort              (u^2 s) int u^2 dt with each u_n zero-order held over one period:
//                       Ts sum_n u_n^2 (the last sample's period included).
//   max_abs_u           (u) max_n |u_n|.
//   chattering_energy   (u^2/s) sum_n (u_n - u_{n-1})^2 / Ts.
//   chattering_tv       (u) total variation sum_n |u_n - u_{n-1}|.
//   chattering_hf_energy (u^2 s) sum_n y_n^2 Ts, y = u through the 2nd-order Butterworth
//                       high-pass of highpass_filter.hpp (cut-off highpass_cutoff_hz),
//                       started in the steady state of u_0.
//   first_reaching_time_s1/s2 (s) the first t_n with |s| < reached_threshold: the
//                       paper's reaching time (first arrival on the surface); T if never.
//   sustained_reaching_time_s1/s2 (s) the first t_n after which |s| < reached_threshold
//                       holds to the end of the run (reached and kept: s2(0) = 0 does not
//                       count when the cart's motion later drives s2 away); T if never.
//                       >= the first reaching time.
//   observer_rms_error  (rad/s^2) sqrt(mean (d - d_hat)^2) over t_n >= observer window
//                       start (default T/2); 0 if no sample falls in the window.
//   steady_state_error_x1/x3  sqrt(mean x_i^2) over t_n >= T - steady_window (rad, m);
//                       0 if no sample falls in the window (a run that stops early is
//                       a failure and penalised instead, objectives/failure_penalty.hpp).
//   failed              (1) 0 for a run the accumulator sees; penalise_failure sets 1, so
//                       its mean over a set is the failure fraction.
//
// The chattering figures (chattering_energy, chattering_tv, chattering_hf_energy) depend
// on Ts for these reaching laws (the discontinuous-looking terms switch once per sample):
// always read them with the Ts they were measured at (every output states it).
#include <algorithm>
#include <array>
#include <cmath>

#include "objectives/highpass_filter.hpp"
#include "objectives/metric_settings.hpp"
#include "objectives/sample.hpp"

namespace smctune {

struct ClosedLoopMetrics {
  double settling_time_x1 = 0.0;
  double settling_time_x2 = 0.0;
  double settling_time_x3 = 0.0;
  double settling_time_x4 = 0.0;
  double overshoot_x1 = 0.0;
  double overshoot_x3 = 0.0;
  double final_abs_x1 = 0.0;
  double final_abs_x3 = 0.0;
  double peak_abs_x3 = 0.0;
  double peak_abs_x4 = 0.0;
  double rise_time_x1 = 0.0;
  double ise_x1 = 0.0;
  double iae_x1 = 0.0;
  double itae_x1 = 0.0;
  double ise_x3 = 0.0;
  double iae_x3 = 0.0;
  double itae_x3 = 0.0;
  double effort = 0.0;
  double max_abs_u = 0.0;
  double chattering_energy = 0.0;
  double chattering_tv = 0.0;
  double chattering_hf_energy = 0.0;
  double first_reaching_time_s1 = 0.0;
  double first_reaching_time_s2 = 0.0;
  double sustained_reaching_time_s1 = 0.0;
  double sustained_reaching_time_s2 = 0.0;
  double observer_rms_error = 0.0;
  double steady_state_error_x1 = 0.0;
  double steady_state_error_x3 = 0.0;
  double failed = 0.0;
};

class ClosedLoopMetricsAccumulator {
 public:
  /// x0: initial plant state; Ts: sample period (s); horizon: T (s), also the "never"
  /// value; observer_window_start: start of the observer RMS window (s).
  ClosedLoopMetricsAccumulator(const std::array<double, 4>& x0, double Ts, double horizon,
                               double observer_window_start, const MetricSettings& settings = {})
      : Ts_(Ts),
        horizon_(horizon),
        abs_x1_0_(std::abs(x0[0])),
        x1_overshoot_is_absolute_(x0[0] == 0.0),
        overshoot_sign_x1_(x0[0] > 0.0 ? -1.0 : 1.0),
        x3_overshoot_is_absolute_(x0[2] == 0.0),
        overshoot_sign_x3_(x0[2] > 0.0 ? -1.0 : 1.0),
        rise_from_(settings.rise_from * std::abs(x0[0])),
        rise_to_(settings.rise_to * std::abs(x0[0])),
        reached_threshold_(settings.reached_threshold),
        observer_window_start_(observer_window_start),
        // Samples within 1e-9 Ts of the window start count (t_n = n Ts is rounded).
        steady_window_start_(horizon - settings.steady_window - 1e-9 * Ts),
        highpass_(settings.highpass_cutoff_hz, Ts) {
    for (int i = 0; i < 4; ++i) {
      const SettlingBand& b = settings.bands[i];
      band_[i] = b.relative ? (x0[i] != 0.0 ? b.width * std::abs(x0[i]) : b.if_zero) : b.width;
    }
  }

  /// Feeds one sample. `control_applied` is false for the sample at the horizon t_N,
  /// whose u is computed but never held over a period: it counts for the state metrics
  /// (settling, overshoot, ISE, ...) but not for effort, chattering or max |u|, so that
  /// effort = sum_{n<N} u_n^2 Ts is exactly int_0^T u^2 dt of the held control.
  void add(const Sample& s, bool control_applied = true) {
    for (int i = 0; i < 4; ++i) {
      if (std::abs(s.x[i]) > band_[i]) settled_from_[i] = -1.0;
      else if (settled_from_[i] < 0.0) settled_from_[i] = s.t;
    }
    const double e1 = std::abs(s.x[0]), e3 = std::abs(s.x[2]);
    m_.overshoot_x1 = std::max(m_.overshoot_x1, x1_overshoot_is_absolute_ ? e1 : overshoot_sign_x1_ * s.x[0]);
    m_.overshoot_x3 = std::max(m_.overshoot_x3, x3_overshoot_is_absolute_ ? e3 : overshoot_sign_x3_ * s.x[2]);
    m_.final_abs_x1 = e1;
    m_.final_abs_x3 = e3;
    m_.peak_abs_x3 = std::max(m_.peak_abs_x3, e3);
    m_.peak_abs_x4 = std::max(m_.peak_abs_x4, std::abs(s.x[3]));
    if (rise_start_ < 0.0 && e1 <= rise_from_) rise_start_ = s.t;
    if (rise_end_ < 0.0 && e1 <= rise_to_) rise_end_ = s.t;
    if (has_previous_) {
      const double dt = s.t - previous_t_;
      const double du = s.u - previous_u_;
      m_.ise_x1 += 0.5 * dt * (previous_e1_ * previous_e1_ + e1 * e1);
      m_.iae_x1 += 0.5 * dt * (previous_e1_ + e1);
      m_.itae_x1 += 0.5 * dt * (previous_t_ * previous_e1_ + s.t * e1);
      m_.ise_x3 += 0.5 * dt * (previous_e3_ * previous_e3_ + e3 * e3);
      m_.iae_x3 += 0.5 * dt * (previous_e3_ + e3);
      m_.itae_x3 += 0.5 * dt * (previous_t_ * previous_e3_ + s.t * e3);
      if (control_applied) {
        m_.chattering_tv += std::abs(du);
        du_sq_ += du * du;
      }
    } else {
      highpass_.reset(s.u);
    }
    if (control_applied) {
      const double hf = highpass_.step(s.u);
      hf_sq_ += hf * hf;
      u_sq_ += s.u * s.u;
      m_.max_abs_u = std::max(m_.max_abs_u, std::abs(s.u));
      previous_u_ = s.u;
    }
    previous_t_ = s.t;
    previous_e1_ = e1;
    previous_e3_ = e3;
    has_previous_ = true;
    const bool on_s1 = std::abs(s.s1) < reached_threshold_;
    const bool on_s2 = std::abs(s.s2) < reached_threshold_;
    if (!on_s1) reached_s1_ = -1.0;
    else if (reached_s1_ < 0.0) reached_s1_ = s.t;
    if (!on_s2) reached_s2_ = -1.0;
    else if (reached_s2_ < 0.0) reached_s2_ = s.t;
    if (on_s1 && first_reached_s1_ < 0.0) first_reached_s1_ = s.t;
    if (on_s2 && first_reached_s2_ < 0.0) first_reached_s2_ = s.t;
    if (s.t >= observer_window_start_) {
      const double e = s.d - s.d_hat;
      obs_sq_ += e * e;
      ++obs_count_;
    }
    if (s.t >= steady_window_start_) {
      steady_sq_x1_ += s.x[0] * s.x[0];
      steady_sq_x3_ += s.x[2] * s.x[2];
      ++steady_count_;
    }
  }

  /// Metrics of the samples added so far; "never" values are the horizon.
  ClosedLoopMetrics finish() const {
    ClosedLoopMetrics m = m_;
    const auto settled = [&](int i) { return settled_from_[i] >= 0.0 ? settled_from_[i] : horizon_; };
    m.settling_time_x1 = settled(0);
    m.settling_time_x2 = settled(1);
    m.settling_time_x3 = settled(2);
    m.settling_time_x4 = settled(3);
    m.rise_time_x1 = abs_x1_0_ == 0.0 ? 0.0
                     : (rise_start_ >= 0.0 && rise_end_ >= 0.0) ? rise_end_ - rise_start_
                                                                : horizon_;
    m.chattering_energy = du_sq_ / Ts_;
    m.effort = u_sq_ * Ts_;
    m.chattering_hf_energy = hf_sq_ * Ts_;
    m.sustained_reaching_time_s1 = reached_s1_ >= 0.0 ? reached_s1_ : horizon_;
    m.sustained_reaching_time_s2 = reached_s2_ >= 0.0 ? reached_s2_ : horizon_;
    m.first_reaching_time_s1 = first_reached_s1_ >= 0.0 ? first_reached_s1_ : horizon_;
    m.first_reaching_time_s2 = first_reached_s2_ >= 0.0 ? first_reached_s2_ : horizon_;
    m.observer_rms_error = obs_count_ > 0 ? std::sqrt(obs_sq_ / static_cast<double>(obs_count_)) : 0.0;
    m.steady_state_error_x1 = steady_count_ > 0 ? std::sqrt(steady_sq_x1_ / static_cast<double>(steady_count_)) : 0.0;
    m.steady_state_error_x3 = steady_count_ > 0 ? std::sqrt(steady_sq_x3_ / static_cast<double>(steady_count_)) : 0.0;
    return m;
  }

 private:
  double Ts_;
  double horizon_;
  double abs_x1_0_;
  bool x1_overshoot_is_absolute_;
  double overshoot_sign_x1_;
  bool x3_overshoot_is_absolute_;
  double overshoot_sign_x3_;
  double rise_from_;
  double rise_to_;
  double reached_threshold_;
  double observer_window_start_;
  double steady_window_start_;
  ButterworthHighPass highpass_;
  std::array<double, 4> band_{};
  std::array<double, 4> settled_from_ = {-1.0, -1.0, -1.0, -1.0};
  ClosedLoopMetrics m_{};
  double rise_start_ = -1.0;
  double rise_end_ = -1.0;
  bool has_previous_ = false;
  double previous_t_ = 0.0;
  double previous_u_ = 0.0;
  double previous_e1_ = 0.0;
  double previous_e3_ = 0.0;
  double du_sq_ = 0.0;
  double hf_sq_ = 0.0;
  double u_sq_ = 0.0;
  double reached_s1_ = -1.0;
  double reached_s2_ = -1.0;
  double first_reached_s1_ = -1.0;
  double first_reached_s2_ = -1.0;
  double obs_sq_ = 0.0;
  long obs_count_ = 0;
  double steady_sq_x1_ = 0.0;
  double steady_sq_x3_ = 0.0;
  long steady_count_ = 0;
};

}  // namespace smctune
