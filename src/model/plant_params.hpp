#pragma once
// The parameters of one plant: which registered plant type (sim/plant_registry.hpp) and
// its parameter values, in the order of the type's PlantParameter list. A value type of
// fixed size (scenarios copy it, the ranks of a cluster send it as bytes). Type 0 is the
// cart-inverted pendulum of (33) with the paper's values, so a default PlantParams is the
// paper's plant.
#include <array>
#include <cstdint>

#include "model/plant_description.hpp"

namespace smctune {

struct PlantParams {
  std::uint32_t type = 0;  // index in the plant registry; 0: cart_pendulum
  // Parameter values (units of the type's PlantParameter list); unused slots stay 0.
  std::array<double, max_plant_parameters> values{9.8, 0.5, 0.05, 1.0};
  bool operator==(const PlantParams&) const = default;
};

}  // namespace smctune
