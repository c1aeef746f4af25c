#include "study/study.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "sim/controller_parameters.hpp"
#include "sim/plant_registry.hpp"
#include "study/section_input.hpp"
#include "study/sections.hpp"
#include "study/study_bounds.hpp"
#include "util/study_error.hpp"
#include "study/study_inheritance.hpp"
#include "util/angle_units.hpp"

namespace smctune {
namespace {

// Stream of the index-th [[disturbance]] term of a study with seed `seed`.
std::uint64_t disturbance_seed(std::uint64_t seed, std::uint64_t index) { return seed * 1000003ULL + index; }

using Value = std::variant<double, std::int64_t, std::string, bool, std::vector<std::string>>;
enum class ValueType { real, integer, text, boolean, text_list };

std::string describe(const Value& v) {
  std::ostringstream os;
  os.precision(17);
  std::visit(
      [&](const auto& x) {
        using X = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<X, std::string>) os << '"' << x << '"';
        else if constexpr (std::is_same_v<X, bool>) os << (x ? "true" : "false");
        else if constexpr (std::is_same_v<X, std::vector<std::string>>) {
          os << '[';
          for (std::size_t i = 0; i < x.size(); ++i) os << (i ? ", " : "") << '"' << x[i] << '"';
          os << ']';
        } else os << x;
      },
      v);
  return os.str();
}

double as_real(const Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  return static_cast<double>(std::get<std::int64_t>(v));
}

// A rule returns the text of the rule when `v` breaks it, nothing when it holds. Every
// text comes from util/rule_violation.hpp (rule_positive, rule_between, ...): a key kept
// in a settings struct is checked by the struct's own Validate() (struct_rule below); the
// rules here are of a file's own form of a value (degrees, counts per revolution, 0 for
// "no rate limit", the seed).
using Rule = std::function<std::optional<std::string>(const Value&)>;

std::optional<std::string> rule_text(const Validation& broken) {
  if (broken) return broken->rule;
  return std::nullopt;
}

Rule any() { return [](const Value&) { return std::nullopt; }; }
Rule finite_number(std::string name) {
  return [name](const Value& v) { return rule_text(rule_finite(name, as_real(v))); };
}
Rule open_interval(std::string name, double lo, double hi) {
  return [=](const Value& v) { return rule_text(rule_between(name, as_real(v), lo, hi)); };
}
Rule at_least_zero(std::string name) {
  return [name](const Value& v) { return rule_text(rule_at_least_zero(name, as_real(v))); };
}
Rule integer_between(std::string name, std::int64_t lo, std::int64_t hi) {
  return [=](const Value& v) { return rule_text(rule_integer_between(name, std::get<std::int64_t>(v), lo, hi)); };
}
Rule integer_at_least(std::string name, std::int64_t lo) {
  return [=](const Value& v) { return rule_text(rule_integer_at_least(name, std::get<std::int64_t>(v), lo)); };
}
Rule greater_than(std::string name, double lo) {
  return [=](const Value& v) { return rule_text(rule_greater_than(name, as_real(v), lo)); };
}

// The rule of `key`, a field of a settings struct S: S's own Validate(), run on a default
// S with only this key set by `set`; its violation of this key, if any. (A default S obeys
// every rule; the rules across keys run once every key is read.)
template <class S>
Rule struct_rule(std::string key, std::function<void(S&, const Value&)> set) {
  return [key, set](const Value& v) -> std::optional<std::string> {
    S scratch{};
    set(scratch, v);
    const Validation broken = scratch.Validate();
    if (broken && broken->key == key) return broken->rule;
    return std::nullopt;
  };
}
// A controller parameter by its name (sim/controller_parameters.hpp): ControllerSpec::Validate.
Rule controller_rule(const std::string& name) {
  return struct_rule<ControllerSpec>(name, [name](ControllerSpec& c, const Value& v) { controller_parameter(c, name) = as_real(v); });
}

Rule one_of(std::vector<std::string> choices) {
  return [choices](const Value& v) -> std::optional<std::string> {
    const auto check = [&](const std::string& s) {
      for (const auto& c : choices)
        if (s == c) return true;
      return false;
    };
    bool ok = true;
    if (const auto* s = std::get_if<std::string>(&v)) ok = check(*s);
    else for (const auto& item : std::get<std::vector<std::string>>(v)) ok = ok && check(item);
    if (std::holds_alternative<std::vector<std::string>>(v) && std::get<std::vector<std::string>>(v).empty())
      ok = false;
    if (ok) return std::nullopt;
    std::string r = "one of {";
    for (std::size_t i = 0; i < choices.size(); ++i) r += (i ? ", " : "") + choices[i];
    return r + "}" + (std::holds_alternative<std::vector<std::string>>(v) ? " (non-empty list)" : "");
  };
}

// Only called after one_of({fprl, dprl, pdprl}) has accepted `s`.
LawKind law_from(const std::string& s) { return *parse_law_kind(s); }

struct ParameterSpec {
  std::string section;
  std::string name;
  ValueType type;
  Rule rule;
  std::function<void(Study&, const Value&)> set;
  bool overridable = true;
};

#define REAL_FIELD(expr) [](Study& s, const Value& v) { s.expr = as_real(v); }

// [rig] (sim/rig_settings.hpp): the sensors, the controller's velocity estimator and the
// actuator of docs/model.md "The rig". Counts per revolution set the resolution 2 pi / N;
// rate_limit 0 is "none" (+inf in RigSettings); every other key is its struct's field,
// checked by RigSettings::Validate or (the velocity estimator's) ControllerSpec::Validate.
void add_rig_specs(std::vector<ParameterSpec>& p) {
  const auto real = [&](std::string name, Rule rule, std::function<void(Study&, double)> set) {
    p.push_back({"rig", std::move(name), ValueType::real, std::move(rule),
                 [set](Study& s, const Value& v) { set(s, as_real(v)); }});
  };
  // A [rig] number kept as it is in RigSettings.
  const auto rig_field = [&](const std::string& name, double& (*field)(RigSettings&)) {
    real(name, struct_rule<RigSettings>(name, [field](RigSettings& r, const Value& v) { field(r) = as_real(v); }),
         [field](Study& s, double v) { field(s.simulation.rig) = v; });
  };
  const auto counts = [&](std::string name, bool x1) {
    const std::string rule_name = name;
    p.push_back({"rig", std::move(name), ValueType::integer, integer_between(rule_name, 0, 1LL << 40),
                 [x1](Study& s, const Value& v) {
                   const auto n = std::get<std::int64_t>(v);
                   ChannelSensing& c = x1 ? s.simulation.rig.measurement.x1 : s.simulation.rig.measurement.x3;
                   c.resolution = n == 0 ? 0.0 : 2.0 * std::numbers::pi / static_cast<double>(n);
                 }});
  };
  counts("x1_counts_per_rev", true);
  rig_field("x1_resolution", [](RigSettings& r) -> double& { return r.measurement.x1.resolution; });
  rig_field("x1_noise_std", [](RigSettings& r) -> double& { return r.measurement.x1.noise_std; });
  rig_field("x1_bias", [](RigSettings& r) -> double& { return r.measurement.x1.bias; });
  counts("x3_counts_per_rev", false);
  rig_field("x3_resolution", [](RigSettings& r) -> double& { return r.measurement.x3.resolution; });
  rig_field("x3_noise_std", [](RigSettings& r) -> double& { return r.measurement.x3.noise_std; });
  rig_field("x3_bias", [](RigSettings& r) -> double& { return r.measurement.x3.bias; });
  p.push_back({"rig", "velocity", ValueType::text, one_of({"exact", "difference", "filtered_difference", "levant"}),
               [](Study& s, const Value& v) {
                 const auto& t = std::get<std::string>(v);
                 s.controller.velocity.kind = t == "difference"            ? VelocityEstimate::difference
                                              : t == "filtered_difference" ? VelocityEstimate::filtered_difference
                                              : t == "levant"              ? VelocityEstimate::levant
                                                                           : VelocityEstimate::exact;
               }});
  for (const char* name : {"velocity_tau", "levant_lambda0", "levant_lambda1", "levant_L1", "levant_L3"})
    real(name, controller_rule(name), [name = std::string(name)](Study& s, double v) { controller_parameter(s.controller, name) = v; });
  p.push_back({"rig", "delay_samples", ValueType::integer,
               struct_rule<RigSettings>("delay_samples",
                                        [](RigSettings& r, const Value& v) {
                                          r.measurement.delay_samples = static_cast<int>(std::clamp<std::int64_t>(
                                              std::get<std::int64_t>(v), std::numeric_limits<int>::min(),
                                              std::numeric_limits<int>::max()));
                                        }),
               [](Study& s, const Value& v) {
                 s.simulation.rig.measurement.delay_samples = static_cast<int>(std::get<std::int64_t>(v));
               }});
  p.push_back({"rig", "computation_delay", ValueType::boolean, any(),
               [](Study& s, const Value& v) { s.simulation.rig.actuation.computation_delay = std::get<bool>(v); }});
  real("rate_limit", at_least_zero("rate_limit"), [](Study& s, double v) {
    s.simulation.rig.actuation.rate_limit = v == 0.0 ? std::numeric_limits<double>::infinity() : v;
  });
  rig_field("dead_zone", [](RigSettings& r) -> double& { return r.actuation.dead_zone; });
  rig_field("lag_tau", [](RigSettings& r) -> double& { return r.actuation.lag_tau; });
  rig_field("viscous_friction", [](RigSettings& r) -> double& { return r.actuation.viscous_friction; });
  rig_field("coulomb_friction", [](RigSettings& r) -> double& { return r.actuation.coulomb_friction; });
  rig_field("static_friction", [](RigSettings& r) -> double& { return r.actuation.static_friction; });
  rig_field("stick_velocity", [](RigSettings& r) -> double& { return r.actuation.stick_velocity; });
}

using section_input::node_text;
using section_input::where;

// [study] and [plant] type (the plant's parameters are the type's: plant_parameter_spec).
void add_study_and_plant_specs(std::vector<ParameterSpec>& p) {
  // [study]
  p.push_back({"study", "name", ValueType::text, any(), [](Study& s, const Value& v) { s.name = std::get<std::string>(v); }, false});
  p.push_back({"study", "description", ValueType::text, any(),
               [](Study& s, const Value& v) { s.description = std::get<std::string>(v); }, false});
  p.push_back({"study", "seed", ValueType::integer, integer_at_least("seed", 0),
               [](Study& s, const Value& v) { set_study_seed(s, static_cast<std::uint64_t>(std::get<std::int64_t>(v))); }});
  // [plant]
  // [plant]: the type (the registry's names, read when the rule runs: a program may
  // register its own plants) resets the parameters to that type's defaults; the
  // parameters themselves are the type's (plant_parameter_spec).
  p.push_back({"plant", "type", ValueType::text,
               [](const Value& v) -> std::optional<std::string> {
                 const auto names = plant_type_names();
                 return one_of(names)(v);
               },
               [](Study& s, const Value& v) {
                 const std::uint32_t type = *find_plant_type(std::get<std::string>(v));
                 if (type == s.plant.type) return;  // the same type keeps its parameters
                 s.plant = default_plant_params(type);
                 // Values given for the old type went with it, and so do their records.
                 const auto old_parameter = [](const auto& entry) {
                   return entry.first.starts_with("plant.") && entry.first != "plant.type";
                 };
                 std::erase_if(s.overridden, old_parameter);
                 std::erase_if(s.key_locations, old_parameter);
               }});
}

// [initial] and [simulation].
void add_initial_and_simulation_specs(std::vector<ParameterSpec>& p) {
  const auto real = [&](std::string section, std::string name, Rule rule, std::function<void(Study&, const Value&)> set) {
    p.push_back({std::move(section), std::move(name), ValueType::real, std::move(rule), std::move(set)});
  };
  // [initial]
  real("initial", "x1_deg", open_interval("x1_deg", -90.0, 90.0),
       [](Study& s, const Value& v) { s.x0[0] = radians_from_degrees(as_real(v)); });
  real("initial", "x1", open_interval("x1", -std::numbers::pi / 2, std::numbers::pi / 2), REAL_FIELD(x0[0]));
  real("initial", "x2", finite_number("x2"), REAL_FIELD(x0[1]));
  real("initial", "x3", finite_number("x3"), REAL_FIELD(x0[2]));
  real("initial", "x4", finite_number("x4"), REAL_FIELD(x0[3]));
  // [simulation]: SimulationOptions::Validate's rules (u_max: ControllerSpec's); the
  // file's own form for trajectory_every (>= 1; the struct's 0 is "none kept") and
  // observer_window_start (> -1e-300, i.e. >= 0 up to a denormal; the struct's < 0 is
  // "horizon / 2").
  const auto options_rule = [](const std::string& key, double SimulationOptions::*field) {
    return struct_rule<SimulationOptions>(key, [field](SimulationOptions& o, const Value& v) { o.*field = as_real(v); });
  };
  real("simulation", "Ts", options_rule("Ts", &SimulationOptions::Ts), REAL_FIELD(simulation.Ts));
  p.push_back({"simulation", "substeps", ValueType::integer,
               struct_rule<SimulationOptions>("substeps",
                                              [](SimulationOptions& o, const Value& v) {
                                                o.substeps = static_cast<int>(std::clamp<std::int64_t>(
                                                    std::get<std::int64_t>(v), std::numeric_limits<int>::min(),
                                                    std::numeric_limits<int>::max()));
                                              }),
               [](Study& s, const Value& v) { s.simulation.substeps = static_cast<int>(std::get<std::int64_t>(v)); }});
  real("simulation", "horizon", options_rule("horizon", &SimulationOptions::horizon), REAL_FIELD(simulation.horizon));
  real("simulation", "u_max",
       struct_rule<ControllerSpec>("u_max", [](ControllerSpec& c, const Value& v) { c.u_max = as_real(v); }),
       REAL_FIELD(controller.u_max));
  real("simulation", "fall_limit", options_rule("fall_limit", &SimulationOptions::fall_limit),
       REAL_FIELD(simulation.fall_limit));
  p.push_back({"simulation", "trajectory_every", ValueType::integer,
               integer_between("trajectory_every", 1, std::numeric_limits<int>::max()),
               [](Study& s, const Value& v) { s.simulation.record_every = static_cast<int>(std::get<std::int64_t>(v)); }});
  real("simulation", "observer_window_start", greater_than("observer_window_start", -1e-300),
       REAL_FIELD(simulation.observer_window_start));
}

// [controller]: the laws, z' mode, observer, implementation, fixed time, and the gains.
void add_controller_specs(std::vector<ParameterSpec>& p) {
  const auto real = [&](std::string section, std::string name, Rule rule, std::function<void(Study&, const Value&)> set) {
    p.push_back({std::move(section), std::move(name), ValueType::real, std::move(rule), std::move(set)});
  };
  // [controller]
  p.push_back({"controller", "laws", ValueType::text_list, one_of({"fprl", "dprl", "pdprl"}),
               [](Study& s, const Value& v) {
                 s.laws.clear();
                 for (const auto& l : std::get<std::vector<std::string>>(v)) s.laws.push_back(law_from(l));
               }, false});
  p.push_back({"controller", "law", ValueType::text, one_of({"fprl", "dprl", "pdprl"}),
               [](Study& s, const Value& v) { s.laws = {law_from(std::get<std::string>(v))}; }});
  p.push_back({"controller", "zdot", ValueType::text, one_of({"neglect", "exact"}),
               [](Study& s, const Value& v) {
                 s.controller.zdot = std::get<std::string>(v) == "exact" ? ZdotMode::exact : ZdotMode::neglect;
               }});
  p.push_back({"controller", "observer", ValueType::text, one_of({"none", "standard", "printed"}),
               [](Study& s, const Value& v) {
                 const auto& o = std::get<std::string>(v);
                 s.controller.observer = o == "none" ? ObserverKind::none
                                       : o == "printed" ? ObserverKind::printed
                                                        : ObserverKind::standard;
               }});
  p.push_back({"controller", "implementation", ValueType::text, one_of({"continuous", "discrete"}),
               [](Study& s, const Value& v) {
                 s.controller.implementation = std::get<std::string>(v) == "discrete"
                                                   ? ControllerImplementation::discrete
                                                   : ControllerImplementation::continuous;
               }});
  p.push_back({"controller", "fixed_time", ValueType::boolean, any(),
               [](Study& s, const Value& v) { s.fixed_time = std::get<bool>(v); }});
  // The controller's real parameters (the field map is sim/controller_parameters), each
  // by ControllerSpec::Validate's rule.
  for (const std::string_view name : tunable_controller_parameters()) {
    const std::string key(name);
    if (key == "velocity_tau" || key.starts_with("levant_")) continue;  // [rig] keys
    real("controller", key, controller_rule(key),
         [key](Study& s, const Value& v) { controller_parameter(s.controller, key) = as_real(v); });
  }
}

const std::vector<ParameterSpec>& parameter_specs() {
  static const std::vector<ParameterSpec> specs = [] {
    std::vector<ParameterSpec> p;
    add_study_and_plant_specs(p);
    add_initial_and_simulation_specs(p);
    add_controller_specs(p);
    add_rig_specs(p);
    return p;
  }();
  return specs;
}
#undef REAL_FIELD

// A parameter of the study's plant type as a [plant] key and a --set name: a number,
// finite, > 0 where the type says so (the type's own Validate runs once every key is read).
std::optional<ParameterSpec> plant_parameter_spec(const Study& study, std::string_view name) {
  const RegisteredPlant& plant = registered_plant(study.plant.type);
  const auto index = plant.parameter_index(name);
  if (!index) return std::nullopt;
  // The registered parameter's own rule (plant_parameter_violation, the text
  // validate_plant_params uses); the type's rules across parameters once all are read.
  Rule rule = [type = study.plant.type, i = *index](const Value& v) {
    return rule_text(plant_parameter_violation(registered_plant(type).parameters[i], as_real(v)));
  };
  return ParameterSpec{"plant", std::string(name), ValueType::real, std::move(rule),
                       [i = *index](Study& s, const Value& v) { s.plant.values[i] = as_real(v); }};
}

const ParameterSpec* find_spec(std::string_view section, std::string_view name) {
  for (const auto& s : parameter_specs())
    if (s.name == name && (section.empty() || s.section == section)) return &s;
  return nullptr;
}

[[noreturn]] void refuse(const std::string& at, const std::string& key, const std::string& rule, const std::string& got) {
  throw StudyError(at + ": key '" + key + "': rule " + rule + ", got " + got);
}

std::string type_name(ValueType t) {
  switch (t) {
    case ValueType::real: return "a number";
    case ValueType::integer: return "an integer";
    case ValueType::text: return "a string";
    case ValueType::boolean: return "a boolean";
    case ValueType::text_list: return "an array of strings";
  }
  return "?";
}

// TOML node -> Value of the spec's type, or a refusal naming the expected type.
Value to_value(const toml::node& n, ValueType t, const std::string& at, const std::string& key) {
  switch (t) {
    case ValueType::real:
      if (auto d = n.value_exact<double>()) {
        if (!std::isfinite(*d)) refuse(at, key, "a finite number", node_text(n));  // inf, nan: nothing is unbounded
        return *d;
      }
      if (auto i = n.value_exact<std::int64_t>()) return static_cast<double>(*i);
      break;
    case ValueType::integer:
      if (auto i = n.value_exact<std::int64_t>()) return *i;
      break;
    case ValueType::text:
      if (auto s = n.value_exact<std::string>()) return *s;
      break;
    case ValueType::boolean:
      if (auto b = n.value_exact<bool>()) return *b;
      break;
    case ValueType::text_list:
      if (const auto* a = n.as_array()) {
        std::vector<std::string> out;
        bool ok = true;
        for (const auto& e : *a) {
          if (auto s = e.value_exact<std::string>()) out.push_back(*s);
          else ok = false;
        }
        if (ok) return out;
      }
      break;
  }
  refuse(at, key, "expected " + type_name(t), node_text(n));
}

void apply(Study& study, const ParameterSpec& spec, const Value& v, const std::string& at) {
  if (auto broken = spec.rule(v)) refuse(at, spec.section + "." + spec.name, *broken, describe(v));
  spec.set(study, v);
}

// [[disturbance]]: the terms, each noise term without its own seed on the study's stream.
void parse_disturbance(Study& study, const toml::node& node, const std::string& origin) {
  std::uint64_t index = 0;
  for (DisturbanceTerm term : parse_disturbance_list(node, origin)) {
    if (term.seed_from_study) term.seed = disturbance_seed(study.seed, index);
    ++index;
    study.disturbance.push_back(term);
  }
}

// The module sections, each read once by its own file (study/<name>_section.cpp).
struct ModuleSection {
  std::string_view name;
  void (*read)(Study& study, const toml::table& section, const std::string& origin);
};

constexpr ModuleSection module_sections[] = {
    {"fit", [](Study& s, const toml::table& t, const std::string& o) { s.fit = parse_fit_section(t, o); }},
    {"objective", [](Study& s, const toml::table& t, const std::string& o) { s.objective = parse_objective_section(t, o); }},
    {"pareto", [](Study& s, const toml::table& t, const std::string& o) { s.pareto = parse_pareto_section(t, o); }},
    {"reach", [](Study& s, const toml::table& t, const std::string& o) { s.reach = parse_reach_section(t, o); }},
    {"requirements", [](Study& s, const toml::table& t, const std::string& o) { s.requirements = parse_requirements_section(t, o); }},
    {"scenarios", [](Study& s, const toml::table& t, const std::string& o) { s.scenarios = parse_scenarios_section(t, o); }},
    {"tune", [](Study& s, const toml::table& t, const std::string& o) { s.tune = parse_tune_section(t, o); }},
    {"validate", [](Study& s, const toml::table& t, const std::string& o) { s.validate = parse_validate_section(t, o); }},
};

const ModuleSection* find_module_section(std::string_view name) {
  for (const auto& s : module_sections)
    if (s.name == name) return &s;
  return nullptr;
}

constexpr std::string_view core_sections[] = {"study", "plant", "initial", "simulation", "controller", "rig"};

// [plant]: the type first (it decides which parameters exist and resets them to its
// defaults), then the type's parameters; the type's own rules once all are read.
void parse_plant_section(Study& study, const toml::table& table, const std::string& origin) {
  if (const toml::node* t = table.get("type")) {
    const std::string at = where(origin, t->source());
    apply(study, *find_spec("plant", "type"), to_value(*t, ValueType::text, at, "plant.type"), at);
    study.key_locations["plant.type"] = at;
  }
  for (const auto& [k, v] : table) {
    const std::string key(k.str());
    if (key == "type") continue;
    const std::string kat = where(origin, v.source());
    const std::optional<ParameterSpec> spec = plant_parameter_spec(study, key);
    if (!spec) {
      const RegisteredPlant& plant = registered_plant(study.plant.type);
      refuse(kat, "plant." + key,
             "a parameter of plant '" + plant.name + "' (type, " + plant.parameter_names() + ")", node_text(v));
    }
    apply(study, *spec, to_value(v, ValueType::real, kat, "plant." + key), kat);
    study.key_locations["plant." + key] = kat;
  }
}

}  // namespace

RigSettings parse_rig_profile(const toml::table& table, const std::string& origin, const std::string& path) {
  Study scratch;  // the rig keys' setters write into a study; only its rig is kept
  for (const auto& [k, v] : table) {
    const std::string key(k.str());
    const std::string kat = where(origin, v.source());
    const ParameterSpec* spec = find_spec("rig", key);
    if (!spec) refuse(kat, path + "." + key, "unknown key in a rig (the sensor and actuator keys of [rig])", node_text(v));
    if (key == "velocity" || key == "velocity_tau" || key.starts_with("levant_"))
      refuse(kat, path + "." + key, "the velocity estimator is the controller's: set it in [rig], not in a named rig",
             node_text(v));
    const Value value = to_value(v, spec->type, kat, path + "." + key);
    if (auto broken = spec->rule(value)) refuse(kat, path + "." + key, *broken, describe(value));
    spec->set(scratch, value);
  }
  if (auto broken = scratch.simulation.rig.Validate()) refuse(where(origin, table.source()), path + "." + broken->key,
                                                             broken->rule, broken->value);
  return scratch.simulation.rig;
}

ClosedLoopSpec Study::closed_loop(LawKind law) const {
  ClosedLoopSpec spec;
  spec.plant = plant;
  spec.controller = controller;
  spec.controller.law = law;
  spec.x0 = x0;
  spec.disturbance = Disturbance(disturbance);
  spec.options = simulation;
  return spec;
}

ScenarioBase Study::scenario_base() const {
  ScenarioBase base;
  base.plant = plant;
  base.x0 = x0;
  base.Ts = simulation.Ts;
  base.horizon = simulation.horizon;
  base.disturbance = disturbance;
  base.rig = simulation.rig;
  return base;
}

std::string Study::origin() const { return source.empty() ? std::string("study") : source.string(); }

EvaluationInputs evaluation_inputs(const Study& study, std::string_view scenario_set) {
  EvaluationInputs in;
  in.scenarios = study.scenarios;
  in.scenario_set = std::string(scenario_set);
  in.base = study.scenario_base();
  in.seed = study.seed;
  in.baseline = study.controller;
  in.simulation = study.simulation;
  in.laws = study.laws;
  in.objective = study.objective;
  return in;
}

ScenarioSet resolve_scenario_set(const Study& study, std::string_view name) {
  return resolve_scenario_set(study.scenarios, study.scenario_base(), study.seed, name);
}

std::vector<std::string> scenario_set_names(const Study& study) { return scenario_set_names(study.scenarios); }

Study parse_study(std::string_view text, const std::string& origin) {
  ResolvedStudyDocument resolved = resolve_study_document(text, origin);
  toml::table& doc = resolved.document;
  Study study;
  study.source = origin;
  study.files = std::move(resolved.files);
  study.scenarios.origin = origin;
  study.objective.metrics_at = origin;
  // The seed first: noise terms derive their streams from it.
  if (const auto* s = doc["study"]["seed"].node()) {
    apply(study, *find_spec("study", "seed"), to_value(*s, ValueType::integer, where(origin, s->source()), "study.seed"),
          where(origin, s->source()));
  }
  // Then the problem's and the optimisers' own seeds, [scenarios] seed and [tune] seed
  // (same rule as [study] seed), before any noise term derives its stream from the first
  // (the section readers pass over the key).
  for (const std::string section : {"scenarios", "tune"}) {
    const toml::table* table = doc[section].as_table();
    const toml::node* s = table ? table->get("seed") : nullptr;
    if (!s) continue;
    const std::string key = section + ".seed", at = where(origin, s->source());
    const auto value = std::get<std::int64_t>(to_value(*s, ValueType::integer, at, key));
    if (value < 0) refuse(at, key, "seed >= 0", node_text(*s));
    if (section == "scenarios") set_scenario_seed(study, static_cast<std::uint64_t>(value));
    else set_search_seed(study, static_cast<std::uint64_t>(value));
  }
  bool x1_seen = false;
  for (const auto& [section_key, section_node] : doc) {
    const std::string section(section_key.str());
    const std::string at = where(origin, section_node.source());
    if (section == "disturbance") {
      parse_disturbance(study, section_node, origin);
      continue;
    }
    const bool core = std::find(std::begin(core_sections), std::end(core_sections), section) != std::end(core_sections);
    if (!core) {
      const ModuleSection* reader = find_module_section(section);
      if (!reader) {
        std::string known = "known sections: study, plant, initial, simulation, controller, rig, disturbance";
        for (const auto& s : module_sections) known += std::string(", ") + std::string(s.name);
        refuse(at, section, known, node_text(section_node));
      }
      const auto* table = section_node.as_table();
      if (!table) refuse(at, section, "expected a table", node_text(section_node));
      reader->read(study, *table, origin);
      continue;
    }
    const auto* table = section_node.as_table();
    if (!table) refuse(at, section, "expected a table", node_text(section_node));
    if (section == "plant") {
      parse_plant_section(study, *table, origin);
      continue;
    }
    for (const auto& [k, v] : *table) {
      const std::string key(k.str());
      const std::string kat = where(origin, v.source());
      const ParameterSpec* spec = find_spec(section, key);
      if (!spec) refuse(kat, section + "." + key, "unknown key in [" + section + "]", node_text(v));
      if (section == "study" && key == "seed") continue;
      for (const char* channel : {"x1", "x3"}) {
        const std::string counts = std::string(channel) + "_counts_per_rev", resolution = std::string(channel) + "_resolution";
        if (section == "rig" && (key == counts || key == resolution) &&
            (table->contains(counts) && table->contains(resolution)))
          refuse(kat, section + "." + key, "give " + counts + " or " + resolution + ", not both", node_text(v));
      }
      if (key == "x1" || key == "x1_deg") {
        if (x1_seen) refuse(kat, section + "." + key, "give x1 (rad) or x1_deg, not both", node_text(v));
        x1_seen = true;
      }
      apply(study, *spec, to_value(v, spec->type, kat, section + "." + key), kat);
      study.key_locations[section + "." + key] = kat;
    }
  }
  // The name is a folder under results/: never a path (study/study_bounds.hpp).
  if (auto it = study.key_locations.find("study.name"); it != study.key_locations.end())
    if (auto broken = study_name_violation(study.name))
      refuse(it->second, "study.name", *broken, "\"" + echoed_text(study.name) + "\"");
  validate_study(study);
  return study;
}

Study load_study(const std::filesystem::path& path) {
  // A regular file of at most max_study_file_bytes, every read error refused
  // (study/study_bounds.hpp).
  Study study = parse_study(read_study_file(path), path.string());
  if (!study.key_locations.contains("study.name")) {
    study.name = path.stem().string();
    // Named after its file: the file name must then make a study name.
    if (auto broken = study_name_violation(study.name))
      refuse(path.string(), "study.name", *broken + " (the study has no [study] name and is named after its file)",
             "\"" + echoed_text(study.name) + "\"");
  }
  return study;
}

namespace {

// Bounded runs: horizon / Ts * substeps <= max_rk4_steps for the study's own
// [simulation] and for every scenario of every scenario set (a set may vary Ts).
template <class AtKeys>
void check_run_length(const Study& study, const AtKeys& at_keys) {
  const SimulationOptions& sim = study.simulation;
  const std::string rule = "RK4 steps per run horizon / Ts * substeps <= 1e9";
  const auto steps_text = [&](double Ts) {
    std::ostringstream os;
    os << sim.horizon << " / " << Ts << " * " << sim.substeps << " = " << sim.horizon / Ts * sim.substeps;
    return os.str();
  };
  if (!(sim.rk4_steps() <= max_rk4_steps)) {
    // The key named: of Ts, horizon, substeps the one furthest beyond its default in
    // steps (1e-3 s / Ts, horizon / 10 s, substeps / 1), among those a --set gave if any.
    const SimulationOptions defaults;
    const std::pair<std::string, double> factors[] = {{"simulation.Ts", defaults.Ts / sim.Ts},
                                                      {"simulation.horizon", sim.horizon / defaults.horizon},
                                                      {"simulation.substeps", static_cast<double>(sim.substeps)}};
    bool any_override = false;
    for (const auto& f : factors) any_override = any_override || study.overridden.count(f.first);
    std::string key;
    double largest = -1.0;
    for (const auto& [k, factor] : factors)
      if ((!any_override || study.overridden.count(k)) && factor > largest) key = k, largest = factor;
    refuse(any_override ? at_keys({"simulation.Ts", "simulation.horizon", "simulation.substeps"})
                        : at_keys({std::string_view(key)}),
           key, rule, steps_text(sim.Ts));
  }
  for (const NamedScenarioSet& named : study.scenarios.sets) {
    const std::string& name = named.name;
    const ScenarioSet set = resolve_scenario_set(study, name);
    for (const Scenario& scenario : set.scenarios) {
      if (sim.horizon / scenario.Ts * sim.substeps <= max_rk4_steps) continue;
      // Caused by --set horizon / substeps, or by the set's Ts values.
      std::string at = at_keys({"simulation.horizon", "simulation.substeps"});
      if (!study.overridden.contains("simulation.horizon") && !study.overridden.contains("simulation.substeps"))
        for (const ScenarioAxis& axis : named.axes)
          for (const ScenarioFactor& factor : axis.factors)
            if (factor.info && factor.info->key == FactorKey::Ts) at = factor.at;
      refuse(at, "scenarios.sets." + name + ".Ts",
             rule + " (scenario " + std::to_string(scenario.id) + " of set '" + name + "')", steps_text(scenario.Ts));
    }
  }
}

}  // namespace

void validate_study(const Study& study) {
  const std::string origin = study.origin();
  // Where a rule over `keys` ("section.key") is refused: the --set flags that set any of
  // them (they caused the refusal), else the file position of the first key a file gives.
  const auto at_keys = [&](std::initializer_list<std::string_view> keys) {
    std::string flags;
    for (const auto key : keys)
      if (auto it = study.overridden.find(std::string(key)); it != study.overridden.end())
        flags += (flags.empty() ? "" : ", ") + it->second;
    if (!flags.empty()) return flags;
    for (const auto key : keys)
      if (auto it = study.key_locations.find(std::string(key)); it != study.key_locations.end()) return it->second;
    return origin;
  };
  if (auto broken = validate_plant_params(study.plant))
    refuse(at_keys({"plant." + broken->key, "plant.type"}), "plant." + broken->key, broken->rule, broken->value);
  // Every settings struct's own rules over the whole (each key was checked as it was read;
  // this is the rules' one statement, and catches a setter that broke another field).
  // A violation's key is its study key; its section is the parameter table's.
  const auto refuse_broken = [&](const RuleViolation& broken, const char* fallback_section) {
    const ParameterSpec* spec = find_spec({}, broken.key);
    const std::string key = (spec ? spec->section : std::string(fallback_section)) + "." + broken.key;
    refuse(at_keys({key}), key, broken.rule, broken.value);
  };
  if (auto broken = study.controller.Validate()) refuse_broken(*broken, "controller");
  if (auto broken = study.simulation.Validate()) refuse_broken(*broken, "simulation");
  const ReachingGains& g = study.controller.gains;
  const bool uses_pdprl = std::find(study.laws.begin(), study.laws.end(), LawKind::pdprl) != study.laws.end();
  if (uses_pdprl) {
    const double lhs = g.k + g.k1 + g.k2;
    const double residual = lhs - (g.eps1 + g.eps2);
    if (!(std::abs(residual) <= continuity_tolerance * std::max(1.0, std::abs(lhs)))) {
      std::ostringstream got;
      got.precision(17);
      got << "k + k1 + k2 = " << lhs << ", eps1 + eps2 = " << g.eps1 + g.eps2 << " (residual " << residual << ")";
      refuse(at_keys({"controller.eps2", "controller.eps1", "controller.k", "controller.k1", "controller.k2"}),
             "controller.eps2", "continuity k + k1 + k2 = eps1 + eps2 within 1e-9 relative", got.str());
    }
  }
  if (study.fixed_time) {
    if (std::abs(g.alpha1 + g.alpha2 - 2.0) > 1e-9)
      refuse(at_keys({"controller.alpha2", "controller.alpha1", "controller.fixed_time"}), "controller.alpha2",
             "fixed time: alpha1 + alpha2 = 2", std::to_string(g.alpha1 + g.alpha2));
    if (std::abs(g.beta1 + g.beta2 - 2.0) > 1e-9)
      refuse(at_keys({"controller.beta1", "controller.beta2", "controller.fixed_time"}), "controller.beta1",
             "fixed time: beta1 + beta2 = 2", std::to_string(g.beta1 + g.beta2));
  }
  if (study.simulation.Ts > study.simulation.horizon)
    refuse(at_keys({"simulation.Ts", "simulation.horizon"}), "simulation.Ts", "Ts <= horizon",
           std::to_string(study.simulation.Ts));
  if (study.laws.empty())
    refuse(at_keys({"controller.laws", "controller.law"}), "controller.laws", "at least one law", "[]");
  check_run_length(study, at_keys);
  if (study.simulation.rig.actuation.lag_tau > 0.0 && study.simulation.substeps > max_lag_substeps)
    refuse(at_keys({"rig.lag_tau", "simulation.substeps"}), "simulation.substeps",
           "substeps <= " + std::to_string(max_lag_substeps) + " with an actuator lag (rig.lag_tau > 0)",
           std::to_string(study.simulation.substeps));
  for (const auto& [name, rig] : study.scenarios.rigs)
    if (rig.actuation.lag_tau > 0.0 && study.simulation.substeps > max_lag_substeps)
      refuse(at_keys({"simulation.substeps"}), "simulation.substeps",
             "substeps <= " + std::to_string(max_lag_substeps) + " with an actuator lag (rig '" + name + "')",
             std::to_string(study.simulation.substeps));
  if (!(std::abs(study.x0[0]) < study.simulation.fall_limit)) {
    const bool deg = study.overridden.contains("initial.x1_deg") ||
                     (!study.overridden.contains("initial.x1") && study.key_locations.contains("initial.x1_deg"));
    const std::string key = deg ? "initial.x1_deg" : "initial.x1";
    refuse(at_keys({key, "simulation.fall_limit"}), key,
           "|x1(0)| < fall_limit (" + std::to_string(study.simulation.fall_limit) + " rad)", std::to_string(study.x0[0]) + " rad");
  }
}

namespace {

// One `name=value` override, checked by its own key's rule only (apply_overrides
// validates the cross-key rules once, after every override).
void apply_assignment(Study& study, std::string_view assignment) {
  const std::string at = "--set " + echoed_text(assignment, 256);  // a refusal never repeats a huge argument
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw StudyError(at + ": expected name=value (e.g. --set gamma1=1.2)");
  const std::string name(assignment.substr(0, eq));
  const std::string text(assignment.substr(eq + 1));
  // A study key of that name, else a parameter of the study's plant (plant.<name> names
  // the plant's parameter where a study key has the same name).
  std::optional<ParameterSpec> plant_spec;
  const ParameterSpec* spec = name.starts_with("plant.") ? nullptr : find_spec("", name);
  if (!spec) {
    plant_spec = plant_parameter_spec(study, name.starts_with("plant.") ? std::string_view(name).substr(6) : name);
    if (plant_spec) spec = &*plant_spec;
  }
  if (!spec || !spec->overridable) {
    std::string known;  // the study keys, then the parameters of the study's own plant type
    for (const auto& s : parameter_specs())
      if (s.overridable) known += (known.empty() ? "" : ", ") + s.name;
    for (const PlantParameter& p : registered_plant(study.plant.type).parameters) known += ", " + std::string(p.name);
    throw StudyError(at + ": key '" + echoed_text(name) + "': rule unknown parameter (known: " + known + "), got " +
                     echoed_text(name));
  }
  // Reuse the TOML reader for the value so `--set` and files accept the same literals;
  // a bare word is taken as a string.
  toml::table parsed;
  check_override_value_bounds("v = " + text, at);  // before the parser, as for a file
  try {
    parsed = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    check_override_value_bounds("v = \"" + text + "\"", at);  // this text too reaches the parser
    try {
      parsed = toml::parse("v = \"" + text + "\"");
    } catch (const toml::parse_error&) {
      throw StudyError(at + ": key '" + name + "': rule expected " + type_name(spec->type) + ", got " + echoed_text(text, 256));
    }
  }
  // One value only: text that smuggles in more TOML after it (a newline, then another
  // key) is refused, not silently cut to its first line.
  if (parsed.size() != 1)
    throw StudyError(at + ": key '" + name + "': rule a single value (" + type_name(spec->type) + "), got " +
                     echoed_text(text, 256));
  const toml::node& node = *parsed.get("v");
  apply(study, *spec, to_value(node, spec->type, at, spec->section + "." + spec->name), at);
  study.overridden[spec->section + "." + spec->name] = at;
}

}  // namespace

void apply_overrides(Study& study, const std::vector<std::string>& assignments) {
  for (const auto& assignment : assignments) apply_assignment(study, assignment);
  validate_study(study);
}

void apply_override(Study& study, std::string_view assignment) { apply_overrides(study, {std::string(assignment)}); }

std::optional<std::string> real_parameter_rule_violation(std::string_view name, double value) {
  const ParameterSpec* spec = find_spec("", name);
  if (!spec || spec->type != ValueType::real) throw std::invalid_argument("not a real parameter: " + std::string(name));
  return spec->rule(Value(value));
}

void set_study_seed(Study& study, std::uint64_t seed) {
  set_scenario_seed(study, seed);
  set_search_seed(study, seed);
}

void set_scenario_seed(Study& study, std::uint64_t seed) {
  study.seed = seed;
  for (std::size_t i = 0; i < study.disturbance.size(); ++i)
    if (study.disturbance[i].seed_from_study) study.disturbance[i].seed = disturbance_seed(seed, i);
}

void set_search_seed(Study& study, std::uint64_t seed) { study.search_seed = seed; }

std::vector<std::string> overridable_parameters() {
  std::vector<std::string> out;
  for (const auto& s : parameter_specs())
    if (s.overridable) out.push_back(s.name);
  for (const std::string& type : plant_type_names())  // the plant parameters of every type
    for (const PlantParameter& p : registered_plant(*find_plant_type(type)).parameters)
      if (std::find(out.begin(), out.end(), p.name) == out.end()) out.emplace_back(p.name);
  return out;
}

}  // namespace smctune
