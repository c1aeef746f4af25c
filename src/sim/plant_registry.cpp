#include "sim/plant_registry.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "sim/built_in_plants.hpp"
#include "util/number_text.hpp"

namespace smctune {
namespace {

// Stable references (deque): a RegisteredPlant& stays valid while others are added.
std::deque<RegisteredPlant>& registry() {
  static std::deque<RegisteredPlant> plants = [] {
    std::deque<RegisteredPlant> built_in;
    // The order fixes the indices: 0 is the default PlantParams (the paper's plant).
    built_in.push_back(built_in_cart_pendulum());
    built_in.push_back(built_in_overhead_crane());
    built_in.push_back(built_in_furuta_pendulum());
    return built_in;
  }();
  return plants;
}

}  // namespace

std::optional<std::size_t> RegisteredPlant::parameter_index(std::string_view parameter) const {
  for (std::size_t i = 0; i < parameters.size(); ++i)
    if (parameters[i].name == parameter) return i;
  return std::nullopt;
}

std::string RegisteredPlant::parameter_names() const {
  std::string out;
  for (const PlantParameter& p : parameters) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

std::uint32_t add_plant_type(RegisteredPlant plant) {
  auto& plants = registry();
  const auto refuse = [&](const std::string& why) {
    throw std::invalid_argument("register_plant(\"" + plant.name + "\"): " + why);
  };
  if (plant.name.empty()) refuse("the name is empty");
  if (find_plant_type(plant.name)) refuse("a plant type of this name is registered already");
  if (plant.parameters.empty() || plant.parameters.size() > max_plant_parameters)
    refuse("expected 1 to " + std::to_string(max_plant_parameters) + " parameters, got " +
           std::to_string(plant.parameters.size()));
  // Names a study file or a scenario axis gives another meaning.
  static constexpr std::string_view reserved[] = {"type", "x1", "x1_deg", "x2", "x3", "x4", "Ts", "disturbance",
                                                  "disturbance_scale", "rig", "samples", "seed"};
  for (std::size_t i = 0; i < plant.parameters.size(); ++i) {
    if (plant.parameters[i].name.empty()) refuse("parameter " + std::to_string(i) + " has no name");
    if (std::find(std::begin(reserved), std::end(reserved), plant.parameters[i].name) != std::end(reserved))
      refuse("parameter name '" + std::string(plant.parameters[i].name) +
             "' is reserved (type, x1, x1_deg, x2, x3, x4, Ts, disturbance, disturbance_scale, rig, samples, seed)");
    for (std::size_t j = 0; j < i; ++j)
      if (plant.parameters[j].name == plant.parameters[i].name)
        refuse("parameter '" + std::string(plant.parameters[i].name) + "' is named twice");
  }
  if (!plant.validate || !plant.simulate) refuse("the validation or the scalar kernel is missing");
  for (BatchPlantKernel k : plant.batch)
    if (!k) refuse("a batch kernel is missing (smctune_add_plant_kernels in CMake, docs/user-plants.md)");
  plants.push_back(std::move(plant));
  return static_cast<std::uint32_t>(plants.size() - 1);
}

const RegisteredPlant& registered_plant(std::uint32_t type) {
  const auto& plants = registry();
  if (type >= plants.size()) throw std::invalid_argument("plant type " + std::to_string(type) + " is not registered");
  return plants[type];
}

std::optional<std::uint32_t> find_plant_type(std::string_view name) {
  const auto& plants = registry();
  for (std::size_t i = 0; i < plants.size(); ++i)
    if (plants[i].name == name) return static_cast<std::uint32_t>(i);
  return std::nullopt;
}

std::vector<std::string> plant_type_names() {
  std::vector<std::string> out;
  for (const RegisteredPlant& p : registry()) out.push_back(p.name);
  return out;
}

bool is_plant_parameter_of_any_type(std::string_view name) {
  return std::any_of(registry().begin(), registry().end(),
                     [&](const RegisteredPlant& p) { return p.parameter_index(name).has_value(); });
}

PlantParams default_plant_params(std::uint32_t type) {
  const RegisteredPlant& plant = registered_plant(type);
  PlantParams p;
  p.type = type;
  p.values.fill(0.0);
  for (std::size_t i = 0; i < plant.parameters.size(); ++i) p.values[i] = plant.parameters[i].default_value;
  return p;
}

namespace {

std::size_t index_of(const PlantParams& p, std::string_view name) {
  const RegisteredPlant& plant = registered_plant(p.type);
  if (auto i = plant.parameter_index(name)) return *i;
  throw std::invalid_argument("plant '" + plant.name + "' has no parameter '" + std::string(name) +
                              "' (its parameters: " + plant.parameter_names() + ")");
}

}  // namespace

double plant_parameter(const PlantParams& p, std::string_view name) { return p.values[index_of(p, name)]; }
double& plant_parameter(PlantParams& p, std::string_view name) { return p.values[index_of(p, name)]; }

Validation plant_parameter_violation(const PlantParameter& parameter, double v) {
  if (auto broken = rule_finite(parameter.name, v)) return broken;
  if (parameter.positive) return rule_positive(parameter.name, v);
  return std::nullopt;
}

Validation validate_plant_params(const PlantParams& p) {
  const RegisteredPlant& plant = registered_plant(p.type);
  for (std::size_t i = 0; i < plant.parameters.size(); ++i)
    if (auto broken = plant_parameter_violation(plant.parameters[i], p.values[i])) return broken;
  return plant.validate(std::span<const double>(p.values.data(), plant.parameters.size()));
}

}  // namespace smctune
