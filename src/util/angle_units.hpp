#pragma once
// Degrees <-> radians, written once: deg * pi / 180 and rad * 180 / pi, in that order of
// operations (the bits every study's x1_deg has always turned into).
#include <numbers>

namespace smctune {

constexpr double radians_from_degrees(double degrees) { return degrees * std::numbers::pi / 180.0; }
constexpr double degrees_from_radians(double radians) { return radians * 180.0 / std::numbers::pi; }

/// 180 / pi = 57.29577951308232 (that double exactly): the factor of an angle shown in
/// degrees (tables, figure scales), x * degrees_per_radian.
inline constexpr double degrees_per_radian = 180.0 / std::numbers::pi;
static_assert(degrees_per_radian == 57.29577951308232);

}  // namespace smctune
