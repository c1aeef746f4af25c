// The built-in plant type "furuta_pendulum": its scalar closed loop instantiated here, its batch
// kernels by smctune_add_plant_kernels (CMakeLists.txt).
#include "model/furuta_pendulum.hpp"
#include "sim/built_in_plants.hpp"
#include "sim/register_plant.hpp"

namespace smctune {

RegisteredPlant built_in_furuta_pendulum() { return make_registered_plant<BasicFurutaPendulum>("furuta_pendulum"); }

}  // namespace smctune
