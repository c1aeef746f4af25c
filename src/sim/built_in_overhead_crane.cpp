// The built-in plant type "overhead_crane": its scalar closed loop instantiated here, its batch
// kernels by smctune_add_plant_kernels (CMakeLists.txt).
#include "model/overhead_crane.hpp"
#include "sim/built_in_plants.hpp"
#include "sim/register_plant.hpp"

namespace smctune {

RegisteredPlant built_in_overhead_crane() { return make_registered_plant<BasicOverheadCrane>("overhead_crane"); }

}  // namespace smctune
