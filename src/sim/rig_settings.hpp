#pragma once
// The rig: what a controller on hardware measures and what its force goes through
// (docs/model.md, "The rig"). Study section [rig]; every key optional, the defaults are
// the ideal loop of the paper (exact state at every sample, u applied as computed).
//
// Measurement chain, once per sample period Ts, per measured position channel i = 1, 3
// (x1 the unactuated angle, x3 the actuated coordinate):
//   y_i,k = q_i(x_i(t_k) + bias_i + noise_i,k),   q(v) = Delta round(v / Delta)
//   (Delta = 0: no quantisation; Delta = 2 pi / N for an encoder of N counts per
//   revolution), noise_i,k ~ N(0, noise_std_i^2) from the scenario's measurement stream;
//   the controller sees y_i,k-D (D = delay_samples; before the first D samples, y_i,0).
// Velocity estimate v_i,k from the delayed positions: the controller's own computation
// (control/velocity_estimator.hpp, ControllerSpec::velocity, tunable): exact (the true
// velocity, delayed), difference, filtered_difference (time constant velocity_tau), levant
// (Levant's robust exact differentiator, gains levant_lambda0, levant_lambda1, Lipschitz
// bounds levant_L1, levant_L3 on |y''|).
//
// Actuation chain from the commanded u_k (already clipped to u_max by the controller):
//   computation_delay: u computed from sample k is applied from k+1 (u_-1 = 0);
//   rate limit:  r_k = r_k-1 + clamp(u_k - r_k-1, -R Ts, R Ts)   (r_-1 = 0; R = inf: none)
//   dead zone:   w_k = r_k - clamp(r_k, -delta, delta)
//   lag:         u_a' = (w_k - u_a) / tau_a over [t_k, t_k+1), solved exactly
//                (tau_a = 0: u_a = w_k);  u_a(0) = 0
//   friction on the actuated coordinate x3 (a generalised force, the same sense as u):
//                Karnopp's stick-slip model (sim/actuation_chain.hpp).
//
// Failure behaviour: Validate() names the broken rule ("rig.velocity_tau", "velocity_tau
// > 0 (s)", value); study/ adds file:line:col.
#include <cstdint>
#include <limits>
#include <string_view>

#include "util/rule_violation.hpp"

namespace smctune {

/// Longest measurement delay a study may ask for (samples): the loop keeps a ring
/// buffer of this size on the stack.
inline constexpr int max_delay_samples = 32;
/// Most RK4 substeps per sample period with an actuator lag (the lag's exact factors
/// at the stage instants are a table of 2 substeps + 1 entries on the stack).
inline constexpr int max_lag_substeps = 64;

/// One measured position channel.
struct ChannelSensing {
  double resolution = 0.0;  // quantisation step Delta (rad or m); 0: none
  double noise_std = 0.0;   // standard deviation of the added white noise (rad or m); 0: none
  double bias = 0.0;        // constant offset added before quantisation (rad or m)
  bool operator==(const ChannelSensing&) const = default;
};

struct MeasurementSettings {
  ChannelSensing x1;  // the unactuated angle (rad)
  ChannelSensing x3;  // the actuated coordinate (m, or rad for a rotary arm)
  int delay_samples = 0;        // D: the controller sees y_k-D (samples)
  bool operator==(const MeasurementSettings&) const = default;
};

struct ActuationSettings {
  bool computation_delay = false;  // u computed from sample k applied from k+1
  double rate_limit = std::numeric_limits<double>::infinity();  // R: |du/dt| of the amplifier (u/s)
  double dead_zone = 0.0;         // delta: commands |w| <= delta give no force (u)
  double lag_tau = 0.0;           // tau_a: first-order actuator lag (s); 0: none
  double viscous_friction = 0.0;  // c_v: F = -c_v x4 (u per unit of x4)
  double coulomb_friction = 0.0;  // F_c: sliding friction magnitude (u)
  double static_friction = 0.0;   // F_s: breakaway limit (u); below F_c it is taken as F_c
  double stick_velocity = 1e-4;   // v_s: |x4| < v_s counts as at rest (m/s or rad/s)
  bool operator==(const ActuationSettings&) const = default;
};

struct RigSettings {
  MeasurementSettings measurement;
  ActuationSettings actuation;

  bool operator==(const RigSettings&) const = default;
  /// True when the sensors give the exact positions at once and u is applied as computed.
  /// With the `exact` velocity estimate too, the simulator runs the paper's loop (the
  /// continuous-observer path, bit for bit as before the rig existed).
  // Out of line (rig_settings.cpp), as every member the batch kernels call: no kernel
  // object holds a copy of it or of operator== compiled with its -m flags.
  bool ideal() const;
  /// F_s as used: max(static_friction, coulomb_friction).
  double breakaway_force() const {
    return actuation.static_friction > actuation.coulomb_friction ? actuation.static_friction
                                                                  : actuation.coulomb_friction;
  }
  /// Keys (section rig): x1_resolution, x1_noise_std, x1_bias, x3_..., delay_samples, rate_limit, dead_zone, lag_tau, viscous_friction,
  /// coulomb_friction, static_friction, stick_velocity.
  Validation Validate() const;
};

}  // namespace smctune
