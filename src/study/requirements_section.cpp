// [requirements] -> RequirementsSpec (evaluate/requirements.hpp; keys in docs/requirements.md):
//   <objective> = { aggregate = "mean" | "max" | "percentile" | "cvar", q, alpha, max, min }
// or an array of such tables; max / min: a number, "baseline" or { baseline = factor }.
#include <cmath>

#include "objectives/objective_catalog.hpp"
#include "study/section_input.hpp"
#include "study/sections.hpp"

namespace smctune {
namespace {

using namespace section_input;

RequirementLimit parse_limit(const toml::node& v, const std::string& origin, const std::string& key) {
  const std::string rule = "a number, \"baseline\" or { baseline = factor }";
  if (auto x = number_of(v)) {
    if (!std::isfinite(*x)) refuse(where(origin, v), key, "a finite number", node_text(v));
    return RequirementLimit{false, *x};
  }
  if (v.is_string()) {
    if (*v.value<std::string>() != "baseline") refuse(where(origin, v), key, rule, node_text(v));
    return RequirementLimit{true, 1.0};
  }
  const auto* t = v.as_table();
  if (!t) refuse(where(origin, v), key, rule, node_text(v));
  const toml::node* factor = t->get("baseline");
  if (!factor || t->size() != 1) refuse(where(origin, v), key, "exactly one key: baseline = factor", node_text(v));
  const double f = require_number(*factor, origin, key + ".baseline");
  if (!(f > 0.0) || !std::isfinite(f)) refuse(where(origin, *factor), key + ".baseline", "finite factor > 0", node_text(*factor));
  return RequirementLimit{true, f};
}

Requirement parse_one(const std::string& name, const toml::node& v, const std::string& origin, const std::string& path) {
  Requirement r;
  r.objective = name;
  if (!find_objective(name)) refuse(where(origin, v), path, known_objectives(), '"' + name + '"');
  const auto* t = v.as_table();
  if (!t) refuse(where(origin, v), path, "a table { aggregate, max | min, q | alpha } or an array of them", node_text(v));
  std::string aggregate = "mean";
  if (const auto* a = t->get("aggregate")) {
    aggregate = require_string(*a, origin, path + ".aggregate");
    if (aggregate == "mean") r.aggregate = {AggregateKind::mean, 0.0};
    else if (aggregate == "max") r.aggregate = {AggregateKind::max, 0.0};
    else if (aggregate == "percentile") r.aggregate = {AggregateKind::percentile, 90.0};
    else if (aggregate == "cvar") r.aggregate = {AggregateKind::cvar, 0.9};
    else refuse(where(origin, *a), path + ".aggregate", "one of {mean, max, percentile, cvar}", node_text(*a));
  }
  for (const auto& [k, x] : *t) {
    const std::string key(k.str());
    const std::string full = path + "." + key;
    if (key == "aggregate") continue;
    if (key == "max") r.max = parse_limit(x, origin, full);
    else if (key == "min") r.min = parse_limit(x, origin, full);
    else if (key == "q" && r.aggregate.kind == AggregateKind::percentile) r.aggregate.parameter = require_number(x, origin, full);
    else if (key == "alpha" && r.aggregate.kind == AggregateKind::cvar) r.aggregate.parameter = require_number(x, origin, full);
    else
      refuse(where(origin, x), full,
             "known keys for aggregate \"" + aggregate + "\": aggregate, max, min" +
                 (aggregate == "percentile" ? ", q" : aggregate == "cvar" ? ", alpha" : ""),
             node_text(x));
  }
  if (auto broken = r.Validate()) {
    // Point at the offending key's node when it is written, else at the entry.
    const std::string tail = broken->key.size() > name.size() ? broken->key.substr(name.size() + 1) : "";
    const toml::node* at = &v;
    if (!tail.empty()) {
      const std::string first = tail.substr(0, tail.find('.'));
      if (const toml::node* n = t->get(first)) at = n;
    }
    refuse(where(origin, *at), "requirements." + broken->key, broken->rule, broken->value);
  }
  return r;
}

}  // namespace

RequirementsSpec parse_requirements_section(const toml::table& section, const std::string& origin) {
  RequirementsSpec spec;
  for (const auto& [k, v] : section) {
    const std::string name(k.str());
    const std::string path = "requirements." + name;
    if (const auto* list = v.as_array()) {
      if (list->empty()) refuse(where(origin, v), path, "at least one requirement", "an empty array");
      for (std::size_t i = 0; i < list->size(); ++i)
        spec.requirements.push_back(parse_one(name, *list->get(i), origin, path + "[" + std::to_string(i) + "]"));
    } else {
      spec.requirements.push_back(parse_one(name, v, origin, path));
    }
  }
  if (auto broken = spec.Validate()) refuse(where(origin, section), "requirements." + broken->key, broken->rule, broken->value);
  return spec;
}

}  // namespace smctune
