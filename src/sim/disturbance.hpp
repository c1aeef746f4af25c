#pragma once
// Lumped disturbance d(t) of (25), entering x2' (rad/s^2). A sum of terms:
//
//   constant   d = value
//   step       d = value for t >= t_step, 0 before
//   sine       d = amplitude sin(omega t + phase)      (omega rad/s, phase rad)
//   noise      seeded band-limited noise: sum_{j=1..M} A sin(omega_j t + phi_j), omega_j
//              uniform in (0, omega_c], phi_j uniform in [0, 2 pi), A = rms sqrt(2/M),
//              so its mean square over long windows is rms^2; smooth and defined at any
//              t (RK4 stages need that). The draws come from a SplitMix64 stream of
//              `seed` (bit-identical on every platform).
//
// The paper's case is one sine, amplitude 0.2, omega 1. Built once per scenario; evaluate()
// allocates nothing.
//
// d(t) = constant + sum of the steps reached + sum of the sines, added in that order
// (the order is part of the definition: the batch backend adds the same terms in the same
// order lane by lane, through the one template sum_disturbance below).
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "util/rule_violation.hpp"
#include "util/lane_math.hpp"

namespace smctune {

/// A step and a sine of a disturbance, with lane type T (double, or a batch of one
/// scenario's term per lane). `present` is false for the padding of a batch whose lanes
/// have fewer terms than others: an absent term adds nothing, not even a signed zero.
template <class T>
struct DisturbanceStepTerm {
  T t_step;   // s
  T value;
  MaskOf<T> present = MaskOf<T>(true);
};
template <class T>
struct DisturbanceSineTerm {
  T amplitude;
  T omega;    // rad/s
  T phase;    // rad
  MaskOf<T> present = MaskOf<T>(true);
};

/// d(t) = constant + sum_{steps, t >= t_step} value + sum_{sines} amplitude sin(omega t + phase).
template <class T, class Steps, class Sines>
T sum_disturbance(double t, const T& constant, const Steps& steps, const Sines& sines) {
  T d = constant;
  for (const DisturbanceStepTerm<T>& s : steps) d = select(s.present && T(t) >= s.t_step, T(d + s.value), d);
  for (const DisturbanceSineTerm<T>& s : sines) d = select(s.present, T(d + s.amplitude * sin_of(T(s.omega * t + s.phase))), d);
  return d;
}

struct DisturbanceTerm {
  enum class Kind { constant, step, sine, noise };
  Kind kind = Kind::sine;
  double value = 0.0;       // constant / step level
  double t_step = 0.0;      // step time (s)
  double amplitude = 0.0;   // sine amplitude
  double omega = 1.0;       // sine angular frequency (rad/s)
  double phase = 0.0;       // sine phase (rad)
  double rms = 0.0;         // noise RMS
  double omega_c = 10.0;    // noise cut-off (rad/s)
  int components = 32;      // noise: number of sines M
  std::uint64_t seed = 0;   // noise stream
  bool seed_from_study = false;  // derived from the study seed (re-derived when it changes)

  /// The one rule set of a term, for [[disturbance]] and [scenarios.disturbances] alike:
  /// value, t_step, amplitude, omega, phase finite; rms finite and >= 0; omega_c finite
  /// and > 0; 1 <= components <= 100000. The key is the field's name.
  Validation Validate() const;
};

std::string to_string(DisturbanceTerm::Kind kind);

class Disturbance {
 public:
  Disturbance() = default;
  explicit Disturbance(const std::vector<DisturbanceTerm>& terms);

  /// d(t); inline because the closed loop calls it at every RK4 stage.
  double evaluate(double t) const { return sum_disturbance(t, constant_, steps_, sines_); }
  bool empty() const { return constant_ == 0.0 && steps_.empty() && sines_.empty(); }
  const std::vector<DisturbanceTerm>& terms() const { return terms_; }
  /// The resolved sum (noise expanded into its sines), for the batch backend's SoA copy.
  double constant() const { return constant_; }
  const std::vector<DisturbanceStepTerm<double>>& steps() const { return steps_; }
  const std::vector<DisturbanceSineTerm<double>>& sines() const { return sines_; }

 private:
  std::vector<DisturbanceTerm> terms_;
  double constant_ = 0.0;
  std::vector<DisturbanceStepTerm<double>> steps_;
  std::vector<DisturbanceSineTerm<double>> sines_;
};

}  // namespace smctune
