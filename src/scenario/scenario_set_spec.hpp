#pragma once
// The typed [scenarios] section (scenario/scenario_set.hpp describes the format): named
// disturbance profiles and named sets, each an array of axes of factors. study/ reads
// it from TOML (src/study/scenarios_section.cpp); resolve_scenario_set turns a set into
// scenarios. The `at` strings are the places the values were read (file:line:col), for
// refusals that can only be made once a set is resolved.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/disturbance.hpp"
#include "sim/rig_settings.hpp"
#include "util/rule_violation.hpp"

namespace smctune {

/// Most scenarios a set (or a grid, or a random axis) may hold.
inline constexpr std::size_t max_scenarios = 1'000'000;

// plant_parameter: a parameter of the study's plant type, by its name (g, L, m1, ...:
// sim/plant_registry.hpp).
enum class FactorKey { x1_deg, x1, x2, x3, x4, plant_parameter, Ts, disturbance, disturbance_scale, rig };

struct FactorInfo {
  std::string_view name;
  FactorKey key;
  bool relative_allowed;
};

inline constexpr FactorInfo kFactors[] = {
    {"x1_deg", FactorKey::x1_deg, false}, {"x1", FactorKey::x1, false},
    {"x2", FactorKey::x2, false},         {"x3", FactorKey::x3, false},
    {"x4", FactorKey::x4, false},         {"Ts", FactorKey::Ts, true},
    {"disturbance", FactorKey::disturbance, false}, {"disturbance_scale", FactorKey::disturbance_scale, false},
    {"rig", FactorKey::rig, false},
};

/// Every parameter of any registered plant type (its name is the factor's own).
inline constexpr FactorInfo kPlantParameterFactor{"plant parameter", FactorKey::plant_parameter, true};

struct ScenarioFactor {
  const FactorInfo* info = nullptr;
  std::string name;  // the key as written: x1_deg, m1, Ts, ...
  std::string at;    // location of the factor's value
  std::string path;  // e.g. scenarios.sets.robust[2].m1
  // Deterministic axes: the values (numbers, or multipliers of the nominal when
  // relative, or profile names).
  std::vector<double> numbers;
  std::vector<std::string> names;
  bool relative = false;
  // Random axes: uniform in [lo, hi] (relative: multipliers), or a uniform choice of
  // numbers / names.
  enum class Draw { uniform, choice } draw = Draw::choice;
  double lo = 0.0, hi = 0.0;

  bool takes_names() const { return info->key == FactorKey::disturbance || info->key == FactorKey::rig; }
  std::size_t length() const { return takes_names() ? names.size() : numbers.size(); }
};

struct ScenarioAxis {
  std::string at;
  std::string path;
  bool random = false;
  std::size_t samples = 0;
  std::optional<std::uint64_t> seed;
  std::vector<ScenarioFactor> factors;
  std::size_t length = 0;
};

struct NamedScenarioSet {
  std::string name;
  std::string at;
  std::vector<ScenarioAxis> axes;
};

struct ScenarioSetSpec {
  std::string origin;                          // the file it came from (refusals)
  std::optional<std::string> default_name;
  std::string default_at;
  std::map<std::string, std::vector<DisturbanceTerm>> profiles;
  std::map<std::string, RigSettings> rigs;     // [scenarios.rigs.<name>]: named rigs ("study", "ideal" built in)
  std::vector<NamedScenarioSet> sets;
};

/// "one of {x1_deg, ..., samples, seed}": the keys an axis accepts.
std::string known_factors();
/// The factor named `name` (a plant parameter of any registered type included), nullptr
/// for any other.
const FactorInfo* find_factor(std::string_view name);
/// Domain of each numeric factor: its broken rule (key: the factor's name), nothing when
/// v obeys it.
Validation factor_domain_violation(const FactorInfo& factor, double v);

}  // namespace smctune
