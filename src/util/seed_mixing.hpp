#pragma once
// Seed mixing and hashing, the one copy every module uses (same bits on every machine):
//
//   SplitMix64 (Steele, Lea, Flood 2014): state += 0x9E3779B97F4A7C15, then the
//   finaliser z = (z ^ z>>30) * 0xBF58476D1CE4E5B9; z = (z ^ z>>27) * 0x94D049BB133111EB;
//   z ^ z>>31. splitmix64(x) is that finaliser applied to x + 0x9E3779B97F4A7C15, i.e.
//   one step of the generator from state x.
//   FNV-1a 64 (Fowler, Noll, Vo): h = 14695981039346656037; per byte h = (h ^ c) *
//   1099511628211.
//
// No failure modes: every function is total on its domain.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace smctune {

/// One SplitMix64 step from state x: a bijective 64-bit mix.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// A seed from three integers (order matters); SplitMix64 finalisers between them.
constexpr std::uint64_t stream_seed(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return splitmix64(splitmix64(splitmix64(a) ^ b) ^ c);
}

/// The SplitMix64 generator: a tiny, fully specified stream, so draws are identical
/// everywhere.
struct SplitMix64 {
  std::uint64_t state;
  constexpr std::uint64_t next() {
    const std::uint64_t z = splitmix64(state);
    state += 0x9E3779B97F4A7C15ULL;
    return z;
  }
  /// Uniform in [0, 1): the top 53 bits.
  constexpr double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

/// The FNV-1a 64 offset basis.
inline constexpr std::uint64_t fnv1a64_basis = 14695981039346656037ULL;

/// FNV-1a, 64 bits, of the bytes of `text`, from `basis` (the standard one by default).
constexpr std::uint64_t fnv1a64(std::string_view text, std::uint64_t basis = fnv1a64_basis) {
  std::uint64_t h = basis;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

/// fnv1a64(bytes) as 16 lowercase hex digits: how provenance objects and run.json print a
/// file's hash.
inline std::string fnv1a64_hex(std::string_view bytes) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  return hash;
}

}  // namespace smctune
