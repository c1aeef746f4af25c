#pragma once
// The plant types smctune simulates, by name (docs/user-plants.md). Each registered type
// carries its description (parameters, coordinate names, validation) and its simulation
// kernels: the scalar closed loop and the batch backend at each vector width, all
// instantiated for the type by register_plant<P> (sim/register_plant.hpp). The built-in
// plants (cart_pendulum, overhead_crane, furuta_pendulum) are registered the same way
// before anything else, so type 0 is the cart-pendulum.
//
// Registration happens at program start, before any study is read: the registry is not
// guarded against registration concurrent with use. A type's index is its position in
// registration order, the same in every rank of a cluster (same program, same order).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "model/plant_params.hpp"
#include "sim/simulation.hpp"

namespace smctune {

struct ScenarioBatch;  // sim/batch_simulation.hpp

class ExternalController;  // sim/external_controller.hpp

/// One closed-loop run of the type: the true plant `plant`, the controller's model `model`;
/// external: applied in place of `controller` when not null (software in the loop).
using ScalarPlantKernel = SimulationResult (*)(const PlantParams& plant, const PlantParams& model,
                                               const ControllerSpec& controller, const Disturbance& disturbance,
                                               const PlantState<double>& x0, const SimulationOptions& options,
                                               ExternalController* external);
/// The batch backend at one width (sim/batch_simulation.hpp simulate_batch): one
/// controller for every lane, or one per lane.
using BatchPlantKernel = void (*)(const ScenarioBatch& batch, std::span<const ControllerSpec> controllers,
                                  const PlantParams& model, const SimulationOptions& options,
                                  std::span<SimulationResult> out);

struct RegisteredPlant {
  std::string name;                            // [plant] type
  std::vector<PlantParameter> parameters;      // at most max_plant_parameters
  std::array<PlantCoordinate, 2> coordinates;  // x1, x3
  PlantCoordinate input;                       // u
  Validation (*validate)(std::span<const double> values) = nullptr;  // the type's own rules
  ScalarPlantKernel simulate = nullptr;
  std::string c_terms;                         // the model's terms in C (export; empty: none)
  std::array<BatchPlantKernel, 4> batch{};     // widths 16, 8, 4, 2

  /// Position of the parameter `name`, nothing when the type has none of that name.
  std::optional<std::size_t> parameter_index(std::string_view parameter) const;
  /// "g, L, m1, m2": the parameter names, for refusals.
  std::string parameter_names() const;
};

/// Adds a type (register_plant<P> is the way to build one). Throws std::invalid_argument
/// for an empty or taken name, no or too many parameters, a parameter name given twice,
/// or a missing kernel.
std::uint32_t add_plant_type(RegisteredPlant plant);
/// The type of index `type`; throws std::invalid_argument for an index never registered.
const RegisteredPlant& registered_plant(std::uint32_t type);
/// The index of the type named `name`, nothing for a name never registered.
std::optional<std::uint32_t> find_plant_type(std::string_view name);
/// Every registered name, in registration order.
std::vector<std::string> plant_type_names();
/// Every parameter name of any registered type (scenario axes, `--set`).
bool is_plant_parameter_of_any_type(std::string_view name);

/// The type's default parameters.
PlantParams default_plant_params(std::uint32_t type);
/// The value of parameter `name` of p's type; throws std::invalid_argument naming the
/// type's parameters when it has none of that name.
double plant_parameter(const PlantParams& p, std::string_view name);
double& plant_parameter(PlantParams& p, std::string_view name);
/// One parameter's own rule: "<name> finite", and "<name> > 0" for a positive one.
Validation plant_parameter_violation(const PlantParameter& parameter, double value);
/// Every value by plant_parameter_violation, then the type's own Validate. The key of a
/// violation is the parameter's name.
Validation validate_plant_params(const PlantParams& p);

}  // namespace smctune
