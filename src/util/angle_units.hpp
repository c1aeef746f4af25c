#pragma once
// Degrees <-> radians, written once: deg * pi / 180 and rad * 180 / pi, in that order of
// operations (the bits every study's x1_deg has always turned into).
#include <numbers>

namespace smctune {

constexpr double radians_from_degrees(double degrees) { return degrees * std::numbers::pi / 180.0; }
constexpr double degrees_from_radians(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace smctune
