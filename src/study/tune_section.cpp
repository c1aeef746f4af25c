// [tune] -> TuneSettings (tune/tune_settings.hpp describes the section). Per-key rules
// here, as each key is read; the cross-key rules are TuneSettings::Validate().
#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/controller_parameters.hpp"
#include "study/section_input.hpp"
#include "study/sections.hpp"
#include "study/study.hpp"
#include "tune/nlopt_algorithm.hpp"
#include "util/number_text.hpp"

namespace smctune {
namespace {

using section_input::where;
inline std::string text_of(const toml::node& node) { return section_input::node_text(node); }

[[noreturn]] void refuse(const std::string& at, const std::string& key, const std::string& rule, const std::string& got) {
  throw StudyError(at + ": key 'tune." + key + "': rule " + rule + ", got " + got);
}

double number(const toml::node& node, const std::string& origin, const std::string& key) {
  if (auto d = node.value_exact<double>()) return *d;
  if (auto i = node.value_exact<std::int64_t>()) return static_cast<double>(*i);
  refuse(where(origin, node), key, "expected a number", text_of(node));
}

std::int64_t integer(const toml::node& node, const std::string& origin, const std::string& key) {
  if (auto i = node.value_exact<std::int64_t>()) return *i;
  refuse(where(origin, node), key, "expected an integer", text_of(node));
}

std::string text(const toml::node& node, const std::string& origin, const std::string& key) {
  if (auto s = node.value_exact<std::string>()) return *s;
  refuse(where(origin, node), key, "expected a string", text_of(node));
}

bool boolean(const toml::node& node, const std::string& origin, const std::string& key) {
  if (auto b = node.value_exact<bool>()) return *b;
  refuse(where(origin, node), key, "expected a boolean", text_of(node));
}

double non_negative(const toml::node& node, const std::string& origin, const std::string& key) {
  const double v = number(node, origin, key);
  if (!(v >= 0.0) || !std::isfinite(v)) refuse(where(origin, node), key, key.substr(key.rfind('.') + 1) + " >= 0 (finite)", text_of(node));
  return v;
}

// The admissible range of a searchable name: the study parser's rule, or (0, 1) for the
// share of eps1 in k + k1 + k2 under elimination.
std::optional<std::string> range_violation(const std::string& name, double v) {
  if (name == "eps1_share") {
    if (v > 0.0 && v < 1.0) return std::nullopt;
    return "0 < eps1_share < 1";
  }
  return real_parameter_rule_violation(name, v);
}

std::string known_names() {
  std::string out;
  for (auto n : tunable_controller_parameters()) out += (out.empty() ? "" : ", ") + std::string(n);
  return out + ", eps1_share";
}

FreeParameter parse_free(const std::string& name, const toml::node& node, const std::string& origin) {
  const std::string key = "free." + name;
  const std::string at = where(origin, node);
  if (name != "eps1_share" && !is_tunable_controller_parameter(name))
    refuse(at, key, "a tunable controller parameter (" + known_names() + ")", text_of(node));
  const toml::table* t = node.as_table();
  if (!t) refuse(at, key, "expected a table { lower = ..., upper = ..., log = false }", text_of(node));
  FreeParameter p;
  p.name = name;
  p.at = at;
  bool has_lower = false, has_upper = false;
  for (const auto& [k, v] : *t) {
    const std::string field(k.str());
    const std::string fkey = key + "." + field;
    if (field == "lower") {
      p.lower = number(v, origin, fkey);
      has_lower = true;
    } else if (field == "upper") {
      p.upper = number(v, origin, fkey);
      has_upper = true;
    } else if (field == "log") {
      p.log_scale = boolean(v, origin, fkey);
    } else {
      refuse(where(origin, v), fkey, "unknown key (known: lower, upper, log)", text_of(v));
    }
  }
  if (!has_lower) refuse(at, key + ".lower", "required", "nothing");
  if (!has_upper) refuse(at, key + ".upper", "required", "nothing");
  const auto bound_at = [&](const char* f) { return where(origin, *t->get(f)); };
  if (auto broken = range_violation(name, p.lower)) refuse(bound_at("lower"), key + ".lower", *broken, number_text(p.lower));
  if (auto broken = range_violation(name, p.upper)) refuse(bound_at("upper"), key + ".upper", *broken, number_text(p.upper));
  if (!std::isfinite(p.lower) || !std::isfinite(p.upper))
    refuse(at, key, "finite bounds", number_text(p.lower) + ", " + number_text(p.upper));
  if (!(p.lower < p.upper))
    refuse(bound_at("upper"), key + ".upper", "lower < upper", number_text(p.lower) + " >= " + number_text(p.upper));
  if (p.log_scale && !(p.lower > 0.0))
    refuse(bound_at("lower"), key + ".lower", "lower > 0 on a log scale", number_text(p.lower));
  return p;
}

TuneStage parse_stage(const toml::node& node, std::size_t index, const std::string& origin) {
  const std::string key = "stage[" + std::to_string(index) + "]";
  const std::string at = where(origin, node);
  const toml::table* t = node.as_table();
  if (!t) refuse(at, key, "expected a table ([[tune.stage]])", text_of(node));
  TuneStage s;
  s.at = at;
  bool has_algorithm = false, has_local_budget = false;
  for (const auto& [k, v] : *t) {
    const std::string field(k.str());
    const std::string fkey = key + "." + field;
    const std::string vat = where(origin, v);
    if (field == "algorithm") {
      s.algorithm = text(v, origin, fkey);
      if (!find_nlopt_algorithm(s.algorithm))
        refuse(vat, fkey, "one of {" + nlopt_algorithm_names([](const NloptAlgorithmInfo&) { return true; }) + "}",
               text_of(v));
      has_algorithm = true;
    } else if (field == "local") {
      s.local = text(v, origin, fkey);
      const NloptAlgorithmInfo* a = find_nlopt_algorithm(s.local);
      if (!a || a->global || a->needs_local)
        refuse(vat, fkey,
               "a local algorithm, one of {" +
                   nlopt_algorithm_names([](const NloptAlgorithmInfo& i) { return !i.global && !i.needs_local; }) + "}",
               text_of(v));
    } else if (field == "max_evaluations") {
      const std::int64_t n = integer(v, origin, fkey);
      if (n < 1 || n > 100000000) refuse(vat, fkey, "1 <= max_evaluations <= 1e8", text_of(v));
      s.max_evaluations = static_cast<long>(n);
    } else if (field == "local_max_evaluations") {
      const std::int64_t n = integer(v, origin, fkey);
      if (n < 1 || n > 100000000) refuse(vat, fkey, "1 <= local_max_evaluations <= 1e8", text_of(v));
      s.local_max_evaluations = static_cast<long>(n);
      has_local_budget = true;
    } else if (field == "max_time") {
      s.max_time = non_negative(v, origin, fkey);
    } else if (field == "ftol_rel") {
      s.ftol_rel = non_negative(v, origin, fkey);
    } else if (field == "xtol_rel") {
      s.xtol_rel = non_negative(v, origin, fkey);
    } else if (field == "initial_step") {
      s.initial_step = non_negative(v, origin, fkey);
      if (s.initial_step > 1.0) refuse(vat, fkey, "0 <= initial_step <= 1 (unit box)", text_of(v));
    } else if (field == "population") {
      const std::int64_t n = integer(v, origin, fkey);
      if (n < 0 || n > 100000) refuse(vat, fkey, "0 <= population <= 100000", text_of(v));
      s.population = static_cast<int>(n);
    } else {
      refuse(vat, fkey,
             "unknown key (known: algorithm, max_evaluations, max_time, ftol_rel, xtol_rel, population, "
             "initial_step, local, local_max_evaluations)",
             text_of(v));
    }
  }
  if (!has_algorithm) refuse(at, key + ".algorithm", "required", "nothing");
  const NloptAlgorithmInfo* a = find_nlopt_algorithm(s.algorithm);
  if (a->needs_local && s.local.empty())
    refuse(at, key + ".local", s.algorithm + " needs a local optimiser (local = \"LN_BOBYQA\", ...)", "nothing");
  if (!a->needs_local && !s.local.empty())
    refuse(where(origin, *t->get("local")), key + ".local", "only GN_MLSL_LDS, AUGLAG, AUGLAG_EQ take a local optimiser",
           "local = \"" + s.local + "\" with " + s.algorithm);
  if (!a->needs_local && has_local_budget)
    refuse(where(origin, *t->get("local_max_evaluations")), key + ".local_max_evaluations",
           "only with GN_MLSL_LDS, AUGLAG, AUGLAG_EQ", s.algorithm);
  return s;
}

std::string at_of(const TuneSettings& s, const std::string& name) {
  for (const auto& p : s.free)
    if (p.name == name) return p.at;
  for (const auto& p : s.fixed)
    if (p.name == name) return p.at;
  return s.at;
}

void parse_free_table(TuneSettings& s, const toml::node& v, const std::string& origin) {
  const toml::table* t = v.as_table();
  if (!t) refuse(where(origin, v), "free", "expected a table ([tune.free])", text_of(v));
  for (const auto& [name, entry] : *t) s.free.push_back(parse_free(std::string(name.str()), entry, origin));
}

void parse_fixed_table(TuneSettings& s, const toml::node& v, const std::string& origin) {
  const toml::table* t = v.as_table();
  if (!t) refuse(where(origin, v), "fixed", "expected a table ([tune.fixed])", text_of(v));
  for (const auto& [name_key, entry] : *t) {
    const std::string name(name_key.str());
    const std::string eat = where(origin, entry);
    if (name != "eps1_share" && !is_tunable_controller_parameter(name))
      refuse(eat, "fixed." + name, "a tunable controller parameter (" + known_names() + ")", text_of(entry));
    const double value = number(entry, origin, "fixed." + name);
    if (auto broken = range_violation(name, value)) refuse(eat, "fixed." + name, *broken, text_of(entry));
    s.fixed.push_back({name, value, eat});
  }
}

// [[tune.stage]]: required, a non-empty array of tables.
void parse_stages(TuneSettings& s, const toml::node* stages, const std::string& origin) {
  if (!stages) refuse(s.at, "stage", "at least one [[tune.stage]]", "none");
  const toml::array* list = stages->as_array();
  if (!list || list->empty()) refuse(where(origin, *stages), "stage", "a non-empty array of tables ([[tune.stage]])", text_of(*stages));
  for (std::size_t i = 0; i < list->size(); ++i) s.stages.push_back(parse_stage(*list->get(i), i, origin));
}

// A broken cross-key rule, refused where its key was written: a free or fixed
// parameter's entry, a stage's table, else the [tune] header.
void refuse_cross_key_rule(const TuneSettings& s) {
  const Validation broken = s.Validate();
  if (!broken) return;
  const std::string& key = broken->key;
  std::string at = s.at;
  if (key.rfind("fixed.", 0) == 0) {
    for (const auto& f : s.fixed)
      if ("fixed." + f.name == key) at = f.at;
  } else if (key.rfind("free.", 0) == 0) {
    at = at_of(s, key.substr(5));
  } else if (key.rfind("stage[", 0) == 0) {
    at = s.stages.at(std::stoul(key.substr(6))).at;
  }
  refuse(at, key, broken->rule, broken->value);
}

}  // namespace

TuneSettings parse_tune_section(const toml::table& section, const std::string& origin) {
  TuneSettings s;
  s.origin = origin;
  s.at = where(origin, section);
  const toml::node* stages = nullptr;
  for (const auto& [k, v] : section) {
    const std::string key(k.str());
    const std::string at = where(origin, v);
    if (key == "law") {
      const std::string law = text(v, origin, key);
      if (auto kind = parse_law_kind(law)) s.law = *kind;
      else refuse(at, key, std::string(law_kind_rule), text_of(v));
    } else if (key == "constraint") {
      const std::string c = text(v, origin, key);
      if (c == "eliminate") s.constraint = ConstraintMode::eliminate;
      else if (c == "equality") s.constraint = ConstraintMode::equality;
      else refuse(at, key, "one of {eliminate, equality}", text_of(v));
    } else if (key == "equality_tolerance") {
      s.equality_tolerance = number(v, origin, key);
      if (!(s.equality_tolerance > 0.0) || !std::isfinite(s.equality_tolerance))
        refuse(at, key, "equality_tolerance > 0", text_of(v));
    } else if (key == "fixed_time") {
      s.fixed_time = boolean(v, origin, key);
    } else if (key == "max_time") {
      s.max_time = non_negative(v, origin, key);
    } else if (key == "nonfinite_cost") {
      s.nonfinite_cost = number(v, origin, key);
      if (!std::isfinite(s.nonfinite_cost) || !(s.nonfinite_cost > 0.0))
        refuse(at, key, "nonfinite_cost > 0 and finite", text_of(v));
    } else if (key == "scenario_set") {
      s.scenario_set = text(v, origin, key);
      if (s.scenario_set.empty()) refuse(at, key, "a set name of [scenarios]", text_of(v));
    } else if (key == "heldout_set") {
      s.heldout_set = text(v, origin, key);
      if (s.heldout_set.empty()) refuse(at, key, "a set name of [scenarios]", text_of(v));
    } else if (key == "reach_time_max") {
      const double m = number(v, origin, key);
      if (!(m > 0.0) || !std::isfinite(m)) refuse(at, key, "reach_time_max > 0 and finite (s)", text_of(v));
      s.reach_time_max = m;
    } else if (key == "reach_time_model") {
      s.reach_time_model = text(v, origin, key);
      if (s.reach_time_model != "exact" && s.reach_time_model != "surrogate")
        refuse(at, key, "one of {exact, surrogate}", text_of(v));
    } else if (key == "reach_time_penalty") {
      s.reach_time_penalty = number(v, origin, key);
      if (!(s.reach_time_penalty > 0.0) || !std::isfinite(s.reach_time_penalty))
        refuse(at, key, "reach_time_penalty > 0 and finite", text_of(v));
    } else if (key == "free") {
      parse_free_table(s, v, origin);
    } else if (key == "fixed") {
      parse_fixed_table(s, v, origin);
    } else if (key == "stage") {
      stages = &v;
    } else if (key == "seed") {
      // The optimisers' seed: read (and checked) by parse_study with the other seeds.
    } else {
      refuse(at, key,
             "unknown key in [tune] (known: seed, law, constraint, equality_tolerance, fixed_time, max_time, "
             "nonfinite_cost, scenario_set, heldout_set, reach_time_max, reach_time_model, reach_time_penalty, free, "
             "fixed, stage)",
             text_of(v));
    }
  }
  parse_stages(s, stages, origin);
  refuse_cross_key_rule(s);
  return s;
}

}  // namespace smctune
