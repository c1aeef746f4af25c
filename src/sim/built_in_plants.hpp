#pragma once
// The registry entries of the built-in plants, each built by make_registered_plant
// (sim/register_plant.hpp) in a translation unit of its own (the scalar closed loop of a
// plant is one large instantiation; apart, they compile in parallel).
#include "sim/plant_registry.hpp"

namespace smctune {

RegisteredPlant built_in_cart_pendulum();    // (33), sim/built_in_cart_pendulum.cpp
RegisteredPlant built_in_overhead_crane();   // model/overhead_crane.hpp
RegisteredPlant built_in_furuta_pendulum();  // model/furuta_pendulum.hpp

}  // namespace smctune
