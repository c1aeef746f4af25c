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
//   chattering_energy_applied, chattering_tv_applied, max_abs_u_applied: the same
//                       figures of the force the actuator applies at the sample instants
//                       (u_applied of objectives/sample.hpp: after computation delay, rate
//                       limit, dead zone and lag of a rig; friction not included); equal
//                       to the commanded ones in the ideal loop.
//   failed              (1) 0 for a run the accumulator sees; penalise_failure sets 1, so
//                       its mean over a set is the failure fraction.
//
// The chattering figures (chattering_energy, chattering_tv, chattering_hf_energy) depend
// on Ts for these reaching laws (the discontinuous-looking terms switch once per sample):
// always read them with the Ts they were measured at (every output states it).
//
// Lane type T: double for one run, or an xsimd batch holding one run per lane (the batch
// backend, docs/batch-backend.md). The same lines serve both: value branches are selects
// (util/lane_math.hpp), and add() takes the mask of lanes still running, so a finished
// lane's metrics stay as they were when it stopped (exactly what the scalar run that
// stops there accumulates).
#include <algorithm>
#include <array>
#include <cmath>

#include "objectives/highpass_filter.hpp"
#include "objectives/metric_settings.hpp"
#include "objectives/sample.hpp"
#include "util/lane_math.hpp"

namespace smctune {

template <class T>
struct BasicClosedLoopMetrics {
  T settling_time_x1 = T(0.0);
  T settling_time_x2 = T(0.0);
  T settling_time_x3 = T(0.0);
  T settling_time_x4 = T(0.0);
  T overshoot_x1 = T(0.0);
  T overshoot_x3 = T(0.0);
  T final_abs_x1 = T(0.0);
  T final_abs_x3 = T(0.0);
  T peak_abs_x3 = T(0.0);
  T peak_abs_x4 = T(0.0);
  T rise_time_x1 = T(0.0);
  T ise_x1 = T(0.0);
  T iae_x1 = T(0.0);
  T itae_x1 = T(0.0);
  T ise_x3 = T(0.0);
  T iae_x3 = T(0.0);
  T itae_x3 = T(0.0);
  T effort = T(0.0);
  T max_abs_u = T(0.0);
  T chattering_energy = T(0.0);
  T chattering_tv = T(0.0);
  T chattering_hf_energy = T(0.0);
  T first_reaching_time_s1 = T(0.0);
  T first_reaching_time_s2 = T(0.0);
  T sustained_reaching_time_s1 = T(0.0);
  T sustained_reaching_time_s2 = T(0.0);
  T observer_rms_error = T(0.0);
  T steady_state_error_x1 = T(0.0);
  T steady_state_error_x3 = T(0.0);
  T failed = T(0.0);
  T chattering_energy_applied = T(0.0);
  T chattering_tv_applied = T(0.0);
  T max_abs_u_applied = T(0.0);

  /// Calls f(a.field, b.field) for every field of two metric sets, in declaration order
  /// (the batch backend copies lane i of a batch's metrics with it).
  template <class U, class F>
  static void for_each_field(BasicClosedLoopMetrics& a, const BasicClosedLoopMetrics<U>& b, F&& f) {
    f(a.settling_time_x1, b.settling_time_x1);
    f(a.settling_time_x2, b.settling_time_x2);
    f(a.settling_time_x3, b.settling_time_x3);
    f(a.settling_time_x4, b.settling_time_x4);
    f(a.overshoot_x1, b.overshoot_x1);
    f(a.overshoot_x3, b.overshoot_x3);
    f(a.final_abs_x1, b.final_abs_x1);
    f(a.final_abs_x3, b.final_abs_x3);
    f(a.peak_abs_x3, b.peak_abs_x3);
    f(a.peak_abs_x4, b.peak_abs_x4);
    f(a.rise_time_x1, b.rise_time_x1);
    f(a.ise_x1, b.ise_x1);
    f(a.iae_x1, b.iae_x1);
    f(a.itae_x1, b.itae_x1);
    f(a.ise_x3, b.ise_x3);
    f(a.iae_x3, b.iae_x3);
    f(a.itae_x3, b.itae_x3);
    f(a.effort, b.effort);
    f(a.max_abs_u, b.max_abs_u);
    f(a.chattering_energy, b.chattering_energy);
    f(a.chattering_tv, b.chattering_tv);
    f(a.chattering_hf_energy, b.chattering_hf_energy);
    f(a.first_reaching_time_s1, b.first_reaching_time_s1);
    f(a.first_reaching_time_s2, b.first_reaching_time_s2);
    f(a.sustained_reaching_time_s1, b.sustained_reaching_time_s1);
    f(a.sustained_reaching_time_s2, b.sustained_reaching_time_s2);
    f(a.observer_rms_error, b.observer_rms_error);
    f(a.steady_state_error_x1, b.steady_state_error_x1);
    f(a.steady_state_error_x3, b.steady_state_error_x3);
    f(a.failed, b.failed);
    f(a.chattering_energy_applied, b.chattering_energy_applied);
    f(a.chattering_tv_applied, b.chattering_tv_applied);
    f(a.max_abs_u_applied, b.max_abs_u_applied);
  }
};
using ClosedLoopMetrics = BasicClosedLoopMetrics<double>;

template <class T>
class BasicClosedLoopMetricsAccumulator {
 public:
  using Mask = MaskOf<T>;

  /// x0: initial plant state (per lane); Ts: sample period (s); horizon: T (s), also the
  /// "never" value; observer_window_start: start of the observer RMS window (s). Ts,
  /// horizon and the settings are shared by every lane.
  BasicClosedLoopMetricsAccumulator(const std::array<T, 4>& x0, double Ts, double horizon,
                                    double observer_window_start, const MetricSettings& settings = {})
      : Ts_(Ts),
        horizon_(horizon),
        abs_x1_0_(abs_of(x0[0])),
        x1_overshoot_is_absolute_(x0[0] == T(0.0)),
        overshoot_sign_x1_(select(x0[0] > T(0.0), T(-1.0), T(1.0))),
        x3_overshoot_is_absolute_(x0[2] == T(0.0)),
        overshoot_sign_x3_(select(x0[2] > T(0.0), T(-1.0), T(1.0))),
        rise_from_(settings.rise_from * abs_of(x0[0])),
        rise_to_(settings.rise_to * abs_of(x0[0])),
        reached_threshold_(settings.reached_threshold),
        observer_window_start_(observer_window_start),
        // Samples within 1e-9 Ts of the window start count (t_n = n Ts is rounded).
        steady_window_start_(horizon - settings.steady_window - 1e-9 * Ts),
        highpass_(settings.highpass_cutoff_hz, Ts) {
    for (int i = 0; i < 4; ++i) {
      const SettlingBand& b = settings.bands[i];
      band_[i] = b.relative ? select(x0[i] != T(0.0), T(b.width * abs_of(x0[i])), T(b.if_zero)) : T(b.width);
    }
  }

  /// Feeds one sample. `control_applied` is false for the sample at the horizon t_N,
  /// whose u is computed but never held over a period: it counts for the state metrics
  /// (settling, overshoot, ISE, ...) but not for effort, chattering or max |u|, so that
  /// effort = sum_{n<N} u_n^2 Ts is exactly int_0^T u^2 dt of the held control.
  /// Only the lanes where `active` holds take the sample (a double: always true).
  void add(const BasicSample<T>& s, bool control_applied = true, const Mask& active = Mask(true)) {
    const T t(s.t);
    for (int i = 0; i < 4; ++i) {
      const T settled = select(abs_of(s.x[i]) > band_[i], T(-1.0), select(settled_from_[i] < T(0.0), t, settled_from_[i]));
      assign_where(active, settled_from_[i], settled);
    }
    const T e1 = abs_of(s.x[0]), e3 = abs_of(s.x[2]);
    assign_where(active, m_.overshoot_x1,
                 select_max(m_.overshoot_x1, select(x1_overshoot_is_absolute_, e1, T(overshoot_sign_x1_ * s.x[0]))));
    assign_where(active, m_.overshoot_x3,
                 select_max(m_.overshoot_x3, select(x3_overshoot_is_absolute_, e3, T(overshoot_sign_x3_ * s.x[2]))));
    assign_where(active, m_.final_abs_x1, e1);
    assign_where(active, m_.final_abs_x3, e3);
    assign_where(active, m_.peak_abs_x3, select_max(m_.peak_abs_x3, e3));
    assign_where(active, m_.peak_abs_x4, select_max(m_.peak_abs_x4, abs_of(s.x[3])));
    assign_where(active && rise_start_ < T(0.0) && e1 <= rise_from_, rise_start_, t);
    assign_where(active && rise_end_ < T(0.0) && e1 <= rise_to_, rise_end_, t);
    if (has_previous_) {
      const double dt = s.t - previous_t_;
      const T du = s.u - previous_u_;
      assign_where(active, m_.ise_x1, T(m_.ise_x1 + 0.5 * dt * (previous_e1_ * previous_e1_ + e1 * e1)));
      assign_where(active, m_.iae_x1, T(m_.iae_x1 + 0.5 * dt * (previous_e1_ + e1)));
      assign_where(active, m_.itae_x1, T(m_.itae_x1 + 0.5 * dt * (previous_t_ * previous_e1_ + s.t * e1)));
      assign_where(active, m_.ise_x3, T(m_.ise_x3 + 0.5 * dt * (previous_e3_ * previous_e3_ + e3 * e3)));
      assign_where(active, m_.iae_x3, T(m_.iae_x3 + 0.5 * dt * (previous_e3_ + e3)));
      assign_where(active, m_.itae_x3, T(m_.itae_x3 + 0.5 * dt * (previous_t_ * previous_e3_ + s.t * e3)));
      if (control_applied) {
        assign_where(active, m_.chattering_tv, T(m_.chattering_tv + abs_of(du)));
        assign_where(active, du_sq_, T(du_sq_ + du * du));
        const T dua = s.u_applied - previous_u_applied_;
        assign_where(active, m_.chattering_tv_applied, T(m_.chattering_tv_applied + abs_of(dua)));
        assign_where(active, dua_sq_, T(dua_sq_ + dua * dua));
      }
    } else {
      highpass_.reset(s.u);
    }
    if (control_applied) {
      const T hf = highpass_.step(s.u, active);
      assign_where(active, hf_sq_, T(hf_sq_ + hf * hf));
      assign_where(active, u_sq_, T(u_sq_ + s.u * s.u));
      assign_where(active, m_.max_abs_u, select_max(m_.max_abs_u, abs_of(s.u)));
      assign_where(active, previous_u_, s.u);
      assign_where(active, m_.max_abs_u_applied, select_max(m_.max_abs_u_applied, abs_of(s.u_applied)));
      assign_where(active, previous_u_applied_, s.u_applied);
    }
    previous_t_ = s.t;
    assign_where(active, previous_e1_, e1);
    assign_where(active, previous_e3_, e3);
    has_previous_ = true;
    const Mask on_s1 = abs_of(s.s1) < T(reached_threshold_);
    const Mask on_s2 = abs_of(s.s2) < T(reached_threshold_);
    assign_where(active, reached_s1_, select(!on_s1, T(-1.0), select(reached_s1_ < T(0.0), t, reached_s1_)));
    assign_where(active, reached_s2_, select(!on_s2, T(-1.0), select(reached_s2_ < T(0.0), t, reached_s2_)));
    assign_where(active && on_s1 && first_reached_s1_ < T(0.0), first_reached_s1_, t);
    assign_where(active && on_s2 && first_reached_s2_ < T(0.0), first_reached_s2_, t);
    if (s.t >= observer_window_start_) {
      const T e = s.d - s.d_hat;
      assign_where(active, obs_sq_, T(obs_sq_ + e * e));
      assign_where(active, obs_count_, T(obs_count_ + 1.0));
    }
    if (s.t >= steady_window_start_) {
      assign_where(active, steady_sq_x1_, T(steady_sq_x1_ + s.x[0] * s.x[0]));
      assign_where(active, steady_sq_x3_, T(steady_sq_x3_ + s.x[2] * s.x[2]));
      assign_where(active, steady_count_, T(steady_count_ + 1.0));
    }
  }

  /// Metrics of the samples added so far; "never" values are the horizon.
  BasicClosedLoopMetrics<T> finish() const {
    using std::sqrt;
    BasicClosedLoopMetrics<T> m = m_;
    const T never(horizon_), zero(0.0);
    const auto settled = [&](int i) { return select(settled_from_[i] >= zero, settled_from_[i], never); };
    m.settling_time_x1 = settled(0);
    m.settling_time_x2 = settled(1);
    m.settling_time_x3 = settled(2);
    m.settling_time_x4 = settled(3);
    m.rise_time_x1 = select(abs_x1_0_ == zero, zero,
                            select(rise_start_ >= zero && rise_end_ >= zero, T(rise_end_ - rise_start_), never));
    m.chattering_energy = du_sq_ / Ts_;
    m.chattering_energy_applied = dua_sq_ / Ts_;
    m.effort = u_sq_ * Ts_;
    m.chattering_hf_energy = hf_sq_ * Ts_;
    m.sustained_reaching_time_s1 = select(reached_s1_ >= zero, reached_s1_, never);
    m.sustained_reaching_time_s2 = select(reached_s2_ >= zero, reached_s2_, never);
    m.first_reaching_time_s1 = select(first_reached_s1_ >= zero, first_reached_s1_, never);
    m.first_reaching_time_s2 = select(first_reached_s2_ >= zero, first_reached_s2_, never);
    m.observer_rms_error = select(obs_count_ > zero, T(sqrt(obs_sq_ / obs_count_)), zero);
    m.steady_state_error_x1 = select(steady_count_ > zero, T(sqrt(steady_sq_x1_ / steady_count_)), zero);
    m.steady_state_error_x3 = select(steady_count_ > zero, T(sqrt(steady_sq_x3_ / steady_count_)), zero);
    return m;
  }

 private:
  static T abs_of(const T& v) {
    using std::abs;
    return abs(v);
  }

  double Ts_;
  double horizon_;
  T abs_x1_0_;
  Mask x1_overshoot_is_absolute_;
  T overshoot_sign_x1_;
  Mask x3_overshoot_is_absolute_;
  T overshoot_sign_x3_;
  T rise_from_;
  T rise_to_;
  double reached_threshold_;
  double observer_window_start_;
  double steady_window_start_;
  BasicButterworthHighPass<T> highpass_;
  std::array<T, 4> band_{};
  std::array<T, 4> settled_from_ = {T(-1.0), T(-1.0), T(-1.0), T(-1.0)};
  BasicClosedLoopMetrics<T> m_{};
  T rise_start_ = T(-1.0);
  T rise_end_ = T(-1.0);
  bool has_previous_ = false;  // shared: every lane starts at t = 0
  double previous_t_ = 0.0;
  T previous_u_ = T(0.0);
  T previous_e1_ = T(0.0);
  T previous_e3_ = T(0.0);
  T du_sq_ = T(0.0);
  T previous_u_applied_ = T(0.0);
  T dua_sq_ = T(0.0);
  T hf_sq_ = T(0.0);
  T u_sq_ = T(0.0);
  T reached_s1_ = T(-1.0);
  T reached_s2_ = T(-1.0);
  T first_reached_s1_ = T(-1.0);
  T first_reached_s2_ = T(-1.0);
  T obs_sq_ = T(0.0);
  T obs_count_ = T(0.0);  // a count, exact in a double
  T steady_sq_x1_ = T(0.0);
  T steady_sq_x3_ = T(0.0);
  T steady_count_ = T(0.0);
};
using ClosedLoopMetricsAccumulator = BasicClosedLoopMetricsAccumulator<double>;

}  // namespace smctune
