#pragma once
// The measurement chain of a rig (sim/rig_settings.hpp, docs/model.md "The rig"): what the
// controller sees at sample k of a run whose true state is x(t_k).
//
//   y_i,k  = q_i(x_i(t_k) + bias_i + sigma_i n_i,k),  q(v) = Delta round(v / Delta)  (i = 1, 3)
//   seen:   y_i,k-D (D = delay_samples; y_i,0 for k < D), and the true velocities of the
//           same delayed sample (for the `exact` estimate)
//   x_hat_k = (y_1,k-D, v_1,k, y_3,k-D, v_3,k),  v from control/velocity_estimator.hpp
//
// round is half away from zero (std::round and xsimd::round agree). n_i,k is the
// standard normal draw (stream of the lane, channel i, sample k) of
// sim/measurement_noise.hpp, computed lane by lane in scalar code, so both backends add
// the same noise. State: a ring buffer of D + 1 samples and two estimators, no allocation.
// T = double or a batch; the settings are shared by every lane, the streams per lane.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "control/velocity_estimator.hpp"
#include "model/affine_plant.hpp"
#include "sim/measurement_noise.hpp"
#include "sim/rig_settings.hpp"
#include "util/lane_math.hpp"

namespace smctune {

template <class T>
using LaneStreams = std::array<std::uint64_t, lane_count<T>()>;

template <class T>
class BasicSensor {
 public:
  /// v: the controller's velocity estimator (ControllerSpec::velocity; G = T: per lane).
  template <class G>
  BasicSensor(const MeasurementSettings& m, const BasicVelocityEstimatorSettings<G>& v, double Ts,
              const LaneStreams<T>& streams)
      : m_(m),
        streams_(streams),
        size_(m.delay_samples + 1),
        v1_(v.kind, Ts, v.tau, v.levant_lambda0, v.levant_lambda1, v.levant_L1),
        v3_(v.kind, Ts, v.tau, v.levant_lambda0, v.levant_lambda1, v.levant_L3) {}

  /// The quantised, biased, noisy position of channel `c` (0: x1, 1: x3) at sample k.
  T sense(const ChannelSensing& s, std::uint64_t channel, long k, const T& x) const {
    using std::round;
    T v = x + s.bias;
    if (s.noise_std > 0.0) {
      alignas(64) double n[lane_count<T>()];
      for (std::size_t lane = 0; lane < lane_count<T>(); ++lane)
        n[lane] = standard_normal_draw(streams_[lane], channel, static_cast<std::uint64_t>(k));
      v = v + s.noise_std * from_lanes<T>(n);
    }
    if (s.resolution > 0.0) v = s.resolution * round(v / s.resolution);
    return v;
  }

  /// What the controller sees at sample k (k = 0, 1, ... in order), x = x(t_k). Called,
  /// not inlined, by the flattened closed loop (its ideal path does not need it).
  [[gnu::noinline]] PlantState<T> measure(long k, const PlantState<T>& x) {
    const PlantState<T> entry{sense(m_.x1, 0, k, x[0]), x[1], sense(m_.x3, 1, k, x[2]), x[3]};
    if (k == 0) {
      ring_.fill(entry);
      v1_.reset(entry[0]);
      v3_.reset(entry[2]);
    }
    ring_[static_cast<std::size_t>(k % size_)] = entry;
    const long oldest = ((k - m_.delay_samples) % size_ + size_) % size_;
    const PlantState<T>& seen = ring_[static_cast<std::size_t>(oldest)];
    return {seen[0], v1_.update(seen[0], seen[1]), seen[2], v3_.update(seen[2], seen[3])};
  }

 private:
  MeasurementSettings m_;
  LaneStreams<T> streams_;
  long size_;
  std::array<PlantState<T>, max_delay_samples + 1> ring_{};
  BasicVelocityEstimator<T> v1_, v3_;
};

}  // namespace smctune
