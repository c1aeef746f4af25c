#include "sim/disturbance.hpp"

#include <cmath>
#include <numbers>

namespace smctune {
namespace {

// SplitMix64: a tiny, fully specified generator, so noise is identical everywhere.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

}  // namespace

std::string to_string(DisturbanceTerm::Kind kind) {
  switch (kind) {
    case DisturbanceTerm::Kind::constant: return "constant";
    case DisturbanceTerm::Kind::step: return "step";
    case DisturbanceTerm::Kind::sine: return "sine";
    case DisturbanceTerm::Kind::noise: return "noise";
  }
  return "?";
}

Disturbance::Disturbance(const std::vector<DisturbanceTerm>& terms) : terms_(terms) {
  for (const DisturbanceTerm& term : terms) {
    switch (term.kind) {
      case DisturbanceTerm::Kind::constant: constant_ += term.value; break;
      case DisturbanceTerm::Kind::step: steps_.push_back({term.t_step, term.value, true}); break;
      case DisturbanceTerm::Kind::sine: sines_.push_back({term.amplitude, term.omega, term.phase, true}); break;
      case DisturbanceTerm::Kind::noise: {
        SplitMix64 rng{term.seed};
        const double amplitude = term.rms * std::sqrt(2.0 / term.components);
        for (int j = 0; j < term.components; ++j) {
          const double omega = term.omega_c * (1.0 - rng.uniform());  // (0, omega_c]
          const double phase = 2.0 * std::numbers::pi * rng.uniform();
          sines_.push_back({amplitude, omega, phase, true});
        }
        break;
      }
    }
  }
}

}  // namespace smctune
