#pragma once
// register_plant<P>(name): a plant type of the class (1)-(4) (the concept PlantType of
// model/plant_description.hpp) becomes a [plant] type of study files, with every verb
// and both backends (docs/user-plants.md). The built-in plants are registered through
// make_registered_plant too (sim/plant_registry.cpp), so there is one way in.
//
//   template <class S> struct Furuta { ... };            // the concept's members
//   int main(int argc, char** argv) {
//     smctune::register_plant<Furuta>("furuta");
//     return smctune::run_cli(argc, argv);               // cli/run_cli.hpp
//   }
//
// The scalar closed loop is instantiated here, in the registering program. The batch
// kernels, one per vector width, are plant_batch_kernel<P, W> (sim/batch_kernel.hpp),
// each compiled with its width's instruction-set flags in a translation unit of its
// own: CMake's smctune_add_plant_kernels(<target> HEADER <file> PLANT <template>)
// generates them (cmake/SmctunePlantKernels.cmake). Without them the program does not
// link (an undefined plant_batch_kernel<P, W>).
#include <algorithm>
#include <array>
#include <span>
#include <string>
#include <utility>

#include "model/plant_description.hpp"
#include "sim/closed_loop.hpp"
#include "sim/controller_dispatch.hpp"
#include "sim/plant_registry.hpp"

namespace smctune {

/// The batch backend of plant type P at width W (8, 4 or 2), defined by the generated
/// per-width translation units (header comment).
template <template <class> class P, int W>
void plant_batch_kernel(const ScenarioBatch& batch, std::span<const ControllerSpec> controllers,
                        const PlantParams& model, const SimulationOptions& options, std::span<SimulationResult> out);

/// P<S> built from the first N values of a PlantParams (N = P's parameter count).
template <template <class> class P, class S = double>
P<S> plant_from_values(const PlantParams& p) {
  constexpr std::size_t N = P<double>::parameters.size();
  std::array<S, N> v;
  for (std::size_t i = 0; i < N; ++i) v[i] = S(p.values[i]);
  return P<S>(v);
}

/// One closed-loop run of P (the scalar backend): the true plant `plant`, the model
/// `model` the controller and the observer assume.
template <template <class> class P>
  requires PlantType<P>
SimulationResult simulate_plant(const PlantParams& plant, const PlantParams& model, const ControllerSpec& controller,
                                const Disturbance& disturbance, const PlantState<double>& x0,
                                const SimulationOptions& options, ExternalController* external) {
  const P<double> truth = plant_from_values<P>(plant), believed = plant_from_values<P>(model);
  constexpr std::size_t N = P<double>::parameters.size();
  const bool mismatch = !std::equal(plant.values.begin(), plant.values.begin() + N, model.values.begin());
  return with_static_controller(controller, [&](const auto& c, const auto& observer) {
    return simulate_closed_loop(truth, believed, c, observer, disturbance, x0, options, mismatch, external);
  });
}

/// The registry entry of P under `name` (add_plant_type adds it).
template <template <class> class P>
  requires PlantType<P>
RegisteredPlant make_registered_plant(std::string name) {
  using Plant = P<double>;
  RegisteredPlant r;
  r.name = std::move(name);
  r.parameters.assign(Plant::parameters.begin(), Plant::parameters.end());
  r.coordinates = {PlantCoordinate(Plant::coordinates[0]), PlantCoordinate(Plant::coordinates[1])};
  r.input = Plant::input;
  r.validate = [](std::span<const double> values) -> Validation {
    constexpr std::size_t N = Plant::parameters.size();
    std::array<double, N> v{};
    std::copy_n(values.begin(), std::min(values.size(), N), v.begin());
    return Plant::Validate(v);
  };
  r.simulate = &simulate_plant<P>;
  if constexpr (requires { Plant::c_terms; }) r.c_terms = Plant::c_terms;
  r.batch = {&plant_batch_kernel<P, 16>, &plant_batch_kernel<P, 8>, &plant_batch_kernel<P, 4>, &plant_batch_kernel<P, 2>};
  return r;
}

/// Registers P as the [plant] type `name` and returns its index. Throws
/// std::invalid_argument for a name taken or an invalid description (add_plant_type).
template <template <class> class P>
  requires PlantType<P>
std::uint32_t register_plant(std::string name) {
  return add_plant_type(make_registered_plant<P>(std::move(name)));
}

}  // namespace smctune
