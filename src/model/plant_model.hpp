#pragma once
// Runtime choice of plant for study files and scenarios. Both plants take the same
// parameter names (docs/parameters.md): g, L, m1 (unactuated body), m2 (actuated body).
#include <string_view>
#include <variant>

#include "model/cart_pendulum.hpp"
#include "model/overhead_crane.hpp"

namespace smctune {

enum class PlantKind { cart_pendulum, overhead_crane };

struct PlantParams {
  PlantKind kind = PlantKind::cart_pendulum;
  double g = 9.8;    // m/s^2
  double L = 0.5;    // m: pendulum half-length / rope length
  double m1 = 0.05;  // kg: pendulum / payload
  double m2 = 1.0;   // kg: cart / trolley
};

using PlantModel = std::variant<CartPendulum, OverheadCrane>;

inline PlantModel make_plant(const PlantParams& p) {
  if (p.kind == PlantKind::overhead_crane) return OverheadCrane({p.g, p.L, p.m1, p.m2});
  return CartPendulum({p.g, p.L, p.m1, p.m2});
}

inline std::string_view to_string(PlantKind kind) {
  return kind == PlantKind::overhead_crane ? OverheadCrane::name : CartPendulum::name;
}

}  // namespace smctune
