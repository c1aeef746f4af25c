#pragma once
// Gaussian white measurement noise, counter-based: the draw of (stream, channel, sample)
// is a pure function of those three integers, so a scenario's noise does not depend on
// the thread, the rank, the batch it runs in or the lanes beside it, and the scalar and
// batch backends see the same bits (the batch computes each lane's draw with this scalar
// code).
//
//   u1, u2 = two uniforms of SplitMix64 seeded with stream_seed(stream, channel, sample),
//   u1 in (0, 1], u2 in [0, 1);   n = sqrt(-2 ln u1) cos(2 pi u2)   (Box-Muller) ~ N(0, 1).
//
// No failure modes: u1 > 0, so the value is finite (|n| < 8.6).
#include <cmath>
#include <cstdint>
#include <numbers>

#include "util/seed_mixing.hpp"

namespace smctune {

inline double standard_normal_draw(std::uint64_t stream, std::uint64_t channel, std::uint64_t sample) {
  SplitMix64 g{stream_seed(stream, channel, sample)};
  const double u1 = 1.0 - g.uniform();
  const double u2 = g.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace smctune
