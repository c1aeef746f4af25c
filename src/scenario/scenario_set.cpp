#include "scenario/scenario_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>

#include "sim/plant_registry.hpp"
#include "util/seed_mixing.hpp"
#include "util/study_error.hpp"
#include "util/number_text.hpp"
#include "util/angle_units.hpp"

namespace smctune {
namespace {

using Stream = SplitMix64;

double nominal_of(const Scenario& base, const ScenarioFactor& f, std::size_t parameter) {
  switch (f.info->key) {
    case FactorKey::plant_parameter: return base.plant.values[parameter];
    case FactorKey::Ts: return base.Ts;
    default: return 1.0;
  }
}

struct Assignment {
  FactorKey key;
  std::size_t parameter = 0;  // plant_parameter: its index in the plant type's list
  double number = 0.0;
  std::string name;       // disturbance, rig: the profile's name
};

void set_number(Scenario& s, const Assignment& a) {
  const double v = a.number;
  switch (a.key) {
    case FactorKey::x1_deg: s.x0[0] = radians_from_degrees(v); break;
    case FactorKey::x1: s.x0[0] = v; break;
    case FactorKey::x2: s.x0[1] = v; break;
    case FactorKey::x3: s.x0[2] = v; break;
    case FactorKey::x4: s.x0[3] = v; break;
    case FactorKey::plant_parameter: s.plant.values[a.parameter] = v; break;
    case FactorKey::Ts: s.Ts = v; break;
    case FactorKey::disturbance_scale: s.disturbance_scale = v; break;
    case FactorKey::disturbance:
    case FactorKey::rig: break;
  }
}

// Per-axis resolved values, one entry per position along the axis.
struct AxisValues {
  std::vector<std::vector<Assignment>> at;  // at[position][factor]
};

AxisValues resolve_axis(const ScenarioAxis& axis, const Scenario& base, std::uint64_t seed, std::string_view set_name,
                        std::size_t axis_index) {
  AxisValues out;
  out.at.resize(axis.length);
  for (const ScenarioFactor& f : axis.factors) {
    std::size_t parameter = 0;  // the index of a plant parameter, found once per factor
    if (f.info->key == FactorKey::plant_parameter) {
      const RegisteredPlant& plant = registered_plant(base.plant.type);
      const auto index = plant.parameter_index(f.name);
      if (!index)
        throw StudyError(f.at + ": key '" + f.path + "': rule a parameter of the study's plant '" + plant.name + "' (" +
                         plant.parameter_names() + "), got " + f.name);
      parameter = *index;
    }
    const double nominal = nominal_of(base, f, parameter);
    Stream stream{stream_seed(axis.seed.value_or(seed), fnv1a64(set_name) + axis_index, fnv1a64(f.name))};
    for (std::size_t j = 0; j < axis.length; ++j) {
      Assignment a{f.info->key, parameter, 0.0, {}};
      if (!axis.random) {
        if (f.takes_names()) a.name = f.names[j];
        else a.number = f.relative ? nominal * f.numbers[j] : f.numbers[j];
      } else if (f.draw == ScenarioFactor::Draw::uniform) {
        const double u = stream.uniform();
        const double v = f.lo + (f.hi - f.lo) * u;
        a.number = f.relative ? nominal * v : v;
      } else {
        const std::size_t n = f.takes_names() ? f.names.size() : f.numbers.size();
        const std::size_t pick = std::min(n - 1, static_cast<std::size_t>(stream.uniform() * static_cast<double>(n)));
        if (f.takes_names()) a.name = f.names[pick];
        else a.number = f.numbers[pick];
      }
      out.at[j].push_back(std::move(a));
    }
  }
  return out;
}

void finish_disturbance(Scenario& s, const ScenarioSetSpec& spec, const ScenarioBase& study, std::uint64_t seed) {
  s.disturbance = s.disturbance_name == "study" ? study.disturbance : spec.profiles.at(s.disturbance_name);
  for (std::size_t k = 0; k < s.disturbance.size(); ++k) {
    DisturbanceTerm& term = s.disturbance[k];
    term.value *= s.disturbance_scale;
    term.amplitude *= s.disturbance_scale;
    term.rms *= s.disturbance_scale;
    if (term.kind == DisturbanceTerm::Kind::noise) {
      const std::uint64_t base_seed = (s.disturbance_name == "study" || term.seed != 0) ? term.seed : seed;
      term.seed = stream_seed(base_seed, s.id, k);
    }
  }
  s.rig = s.rig_name == "study" ? study.rig : s.rig_name == "ideal" ? RigSettings{} : spec.rigs.at(s.rig_name);
  s.measurement_stream = stream_seed(seed, fnv1a64("rig"), s.id);
}

}  // namespace

ScenarioSet resolve_scenario_set(const ScenarioSetSpec& spec, const ScenarioBase& study, std::uint64_t seed,
                                 std::string_view name) {
  Scenario base;
  base.plant = study.plant;
  base.x0 = study.x0;
  base.Ts = study.Ts;

  const NamedScenarioSet* chosen = nullptr;
  std::string wanted(name);
  if (wanted.empty() && spec.default_name) wanted = *spec.default_name;
  if (wanted.empty() && spec.sets.size() == 1) wanted = spec.sets.front().name;
  if (!wanted.empty() && wanted != "base") {
    for (const NamedScenarioSet& s : spec.sets)
      if (s.name == wanted) chosen = &s;
    if (!chosen) {
      std::string known = "a set of [scenarios.sets] or \"base\" (known:";
      for (const std::string& n : scenario_set_names(spec)) known += " " + n;
      throw StudyError(spec.origin + ": key 'scenarios.sets': rule " + known + "), got \"" + wanted + "\"");
    }
  } else if (wanted.empty() && spec.sets.size() > 1) {
    throw StudyError(spec.origin + ": key 'scenarios.default': rule name the set to use when there are several, got nothing");
  }

  ScenarioSet out;
  out.name = chosen ? chosen->name : "base";
  if (!chosen) {
    base.id = 0;
    finish_disturbance(base, spec, study, seed);
    out.scenarios.push_back(std::move(base));
    return out;
  }
  std::vector<AxisValues> axes;
  std::size_t total = 1;
  bool plant_axes = false;  // some axis varies a plant parameter
  for (std::size_t a = 0; a < chosen->axes.size(); ++a) {
    axes.push_back(resolve_axis(chosen->axes[a], base, seed, chosen->name, a));
    total *= chosen->axes[a].length;
    for (const ScenarioFactor& f : chosen->axes[a].factors) {
      out.factors.emplace_back(f.name);
      plant_axes = plant_axes || f.info->key == FactorKey::plant_parameter;
    }
  }
  out.scenarios.reserve(total);
  for (std::size_t i = 0; i < total; ++i) {
    Scenario s = base;
    s.id = i;
    // Mixed-radix digits of i, the last axis fastest.
    std::size_t rest = i;
    std::vector<std::size_t> digit(axes.size());
    for (std::size_t a = axes.size(); a-- > 0;) {
      digit[a] = rest % chosen->axes[a].length;
      rest /= chosen->axes[a].length;
    }
    for (std::size_t a = 0; a < axes.size(); ++a)
      for (const auto& assignment : axes[a].at[digit[a]]) {
        if (assignment.key == FactorKey::disturbance) s.disturbance_name = assignment.name;
        else if (assignment.key == FactorKey::rig) s.rig_name = assignment.name;
        else set_number(s, assignment);
      }
    // The scenario's plant by its type's rules (finite, positive where flagged, its own
    // Validate), refused where the factor of the broken parameter is written.
    if (auto broken = plant_axes ? validate_plant_params(s.plant) : std::nullopt) {
      std::string at = chosen->at, path = "scenarios.sets." + chosen->name + "." + broken->key;
      for (const ScenarioAxis& axis : chosen->axes)
        for (const ScenarioFactor& f : axis.factors)
          if (f.name == broken->key) at = f.at, path = f.path;
      throw StudyError(at + ": key '" + path + "': rule " + broken->rule + ", got " + broken->value + " in scenario " +
                       std::to_string(i));
    }
    if (s.Ts > study.horizon)
      throw StudyError(chosen->at + ": key 'scenarios.sets." + chosen->name + ".Ts': rule Ts <= horizon (" +
                       number_text(study.horizon) + " s), got " + number_text(s.Ts) + " in scenario " +
                       std::to_string(i));
    finish_disturbance(s, spec, study, seed);
    out.scenarios.push_back(std::move(s));
  }
  return out;
}

std::vector<std::string> scenario_set_names(const ScenarioSetSpec& spec) {
  std::vector<std::string> names;
  for (const NamedScenarioSet& s : spec.sets) names.push_back(s.name);
  return names;
}

ClosedLoopSpec scenario_closed_loop(ClosedLoopSpec base, const Scenario& scenario) {
  base.plant = scenario.plant;
  base.x0 = scenario.x0;
  base.options.Ts = scenario.Ts;
  base.options.rig = scenario.rig;
  base.options.measurement_stream = scenario.measurement_stream;
  base.disturbance = Disturbance(scenario.disturbance);
  return base;
}

std::string scenarios_csv(const ScenarioSet& set) {
  // The plant's parameters by their names (g, L, m1, m2 for the cart-pendulum and the crane).
  const RegisteredPlant& plant = registered_plant(set.scenarios.empty() ? 0 : set.scenarios.front().plant.type);
  std::string out = "id,x1_deg,x1,x2,x3,x4,";
  for (const PlantParameter& p : plant.parameters) out += std::string(p.name) + ",";
  out += "Ts,disturbance,disturbance_scale,rig\n";
  char line[640];
  for (const Scenario& s : set.scenarios) {
    std::snprintf(line, sizeof line, "%zu,%.15g,%.17g,%.17g,%.17g,%.17g,", s.id, degrees_from_radians(s.x0[0]), s.x0[0],
                  s.x0[1], s.x0[2], s.x0[3]);
    out += line;
    for (std::size_t k = 0; k < plant.parameters.size(); ++k) out += number_text(s.plant.values[k]) + ",";
    std::snprintf(line, sizeof line, "%.17g,%s,%.17g,%s\n", s.Ts, s.disturbance_name.c_str(), s.disturbance_scale,
                  s.rig_name.c_str());
    out += line;
  }
  return out;
}

}  // namespace smctune
