// [scenarios] -> ScenarioSetSpec (scenario/scenario_set_spec.hpp; the format is described
// in scenario/scenario_set.hpp). Every rule of a set is checked here, when the study is
// read; resolution (scenario/) only checks what needs the resolved values (Ts <= horizon).
#include <algorithm>
#include <cmath>

#include "study/section_input.hpp"
#include "study/sections.hpp"

namespace smctune {
namespace {

using namespace section_input;


std::vector<double> grid_values(const toml::table& t, const toml::node& node, const std::string& origin,
                                const std::string& path) {
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (key != "from" && key != "to" && key != "step" && key != "count" && key != "exclude")
      refuse(where(origin, v), path + "." + key, "a grid takes {from, to, step | count, exclude}", node_text(v));
  }
  const auto* from_node = t.get("from");
  const auto* to_node = t.get("to");
  if (!from_node || !to_node)
    refuse(where(origin, node), path, "a grid needs from and to (and step or count)", node_text(node));
  const double from = require_number(*from_node, origin, path + ".from");
  const double to = require_number(*to_node, origin, path + ".to");
  if (!std::isfinite(from) || !std::isfinite(to) || to < from)
    refuse(where(origin, *to_node), path + ".to", "finite from <= to", number_text(from) + " .. " + number_text(to));
  const auto* step_node = t.get("step");
  const auto* count_node = t.get("count");
  if ((step_node != nullptr) == (count_node != nullptr))
    refuse(where(origin, node), path, "a grid needs exactly one of step, count", node_text(node));
  std::vector<double> values;
  if (step_node) {
    const double step = require_number(*step_node, origin, path + ".step");
    if (!(step > 0.0) || !std::isfinite(step)) refuse(where(origin, *step_node), path + ".step", "step > 0", node_text(*step_node));
    const double n = std::floor((to - from) / step + 1e-9);
    if (n + 1 > static_cast<double>(max_scenarios))
      refuse(where(origin, *step_node), path + ".step", "at most 1000000 grid points", node_text(*step_node));
    for (long k = 0; k <= static_cast<long>(n); ++k) values.push_back(from + static_cast<double>(k) * step);
  } else {
    const auto count = require_integer(*count_node, origin, path + ".count");
    if (count < 1 || count > static_cast<std::int64_t>(max_scenarios))
      refuse(where(origin, *count_node), path + ".count", "1 <= count <= 1000000 (empty grid)", node_text(*count_node));
    if (count == 1) values.push_back(from);
    for (std::int64_t k = 0; count > 1 && k < count; ++k)
      values.push_back(from + (to - from) * static_cast<double>(k) / static_cast<double>(count - 1));
  }
  if (const auto* ex = t.get("exclude")) {
    const auto* arr = ex->as_array();
    if (!arr) refuse(where(origin, *ex), path + ".exclude", "expected an array of numbers", node_text(*ex));
    for (const auto& e : *arr) {
      const double x = require_number(e, origin, path + ".exclude");
      std::erase_if(values, [&](double v) { return std::abs(v - x) <= 1e-9 * std::max(1.0, std::abs(x)); });
    }
  }
  if (values.empty()) refuse(where(origin, node), path, "non-empty grid (every point excluded)", node_text(node));
  return values;
}

// Deterministic factor value: list, grid or relative spread.
void parse_fixed_factor(ScenarioFactor& f, const toml::node& node, const std::string& origin) {
  const bool names = f.takes_names();
  if (const auto* arr = node.as_array()) {
    if (arr->empty()) refuse(f.at, f.path, "non-empty list", "[]");
    for (const auto& e : *arr) {
      if (names) f.names.push_back(require_string(e, origin, f.path));
      else f.numbers.push_back(require_number(e, origin, f.path));
    }
  } else if (const auto* t = node.as_table(); t && !names) {
    if (const auto* rel = t->get("relative")) {
      if (!f.info->relative_allowed)
        refuse(where(origin, *rel), f.path + ".relative", "relative uncertainty only for plant parameters and Ts", node_text(*rel));
      for (const auto& [k, v] : *t)
        if (k.str() != "relative" && k.str() != "points")
          refuse(where(origin, v), f.path + "." + std::string(k.str()), "{relative = r, points = n}", node_text(v));
      const double r = require_number(*rel, origin, f.path + ".relative");
      if (!(r >= 0.0 && r < 1.0)) refuse(where(origin, *rel), f.path + ".relative", "0 <= relative < 1", node_text(*rel));
      std::int64_t points = 2;
      if (const auto* p = t->get("points")) {
        points = require_integer(*p, origin, f.path + ".points");
        if (points < 2 || points > 1001) refuse(where(origin, *p), f.path + ".points", "2 <= points <= 1001", node_text(*p));
      }
      f.relative = true;
      for (std::int64_t k = 0; k < points; ++k)
        f.numbers.push_back(1.0 + r * (-1.0 + 2.0 * static_cast<double>(k) / static_cast<double>(points - 1)));
      return;
    }
    f.numbers = grid_values(*t, node, origin, f.path);
  } else if (node.is_string() && names) {
    f.names.push_back(*node.value<std::string>());
  } else if (auto x = number_of(node); x && !names) {
    f.numbers.push_back(*x);
  } else {
    refuse(f.at, f.path, names ? "a profile name or a list of names" : "a number, a list, a grid or {relative = r}",
           node_text(node));
  }
  if (!f.relative)
    for (double v : f.numbers)
      if (auto broken = factor_domain_violation(*f.info, v)) refuse(f.at, f.path, f.path + " " + broken->rule, broken->value);
}

void parse_random_factor(ScenarioFactor& f, const toml::node& node, const std::string& origin) {
  const bool names = f.takes_names();
  if (const auto* arr = node.as_array()) {
    if (arr->empty()) refuse(f.at, f.path, "non-empty list", "[]");
    f.draw = ScenarioFactor::Draw::choice;
    for (const auto& e : *arr) {
      if (names) f.names.push_back(require_string(e, origin, f.path));
      else f.numbers.push_back(require_number(e, origin, f.path));
    }
    for (double v : f.numbers)
      if (auto broken = factor_domain_violation(*f.info, v)) refuse(f.at, f.path, f.path + " " + broken->rule, broken->value);
    return;
  }
  const auto* t = node.as_table();
  if (!t || names || t->size() != 1)
    refuse(f.at, f.path, "in a random axis: {uniform = [lo, hi]}, {relative = r} or a list to choose from",
           node_text(node));
  f.draw = ScenarioFactor::Draw::uniform;
  if (const auto* u = t->get("uniform")) {
    const auto* arr = u->as_array();
    if (!arr || arr->size() != 2)
      refuse(where(origin, *u), f.path + ".uniform", "[lo, hi] with lo <= hi", node_text(*u));
    f.lo = require_number(*arr->get(0), origin, f.path + ".uniform");
    f.hi = require_number(*arr->get(1), origin, f.path + ".uniform");
    if (!(f.lo <= f.hi)) refuse(where(origin, *u), f.path + ".uniform", "lo <= hi", number_text(f.lo) + ", " + number_text(f.hi));
    for (double v : {f.lo, f.hi})
      if (auto broken = factor_domain_violation(*f.info, v))
        refuse(where(origin, *u), f.path, f.path + " " + broken->rule, broken->value);
  } else if (const auto* rel = t->get("relative")) {
    if (!f.info->relative_allowed)
      refuse(where(origin, *rel), f.path + ".relative", "relative uncertainty only for plant parameters and Ts", node_text(*rel));
    const double r = require_number(*rel, origin, f.path + ".relative");
    if (!(r >= 0.0 && r < 1.0)) refuse(where(origin, *rel), f.path + ".relative", "0 <= relative < 1", node_text(*rel));
    f.relative = true;
    f.lo = 1.0 - r;
    f.hi = 1.0 + r;
  } else {
    refuse(f.at, f.path, "in a random axis: {uniform = [lo, hi]}, {relative = r} or a list to choose from",
           node_text(node));
  }
}

ScenarioAxis parse_axis(const toml::node& node, const std::string& origin, const std::string& path) {
  ScenarioAxis axis;
  axis.at = where(origin, node);
  axis.path = path;
  const auto* t = node.as_table();
  if (!t) refuse(axis.at, path, "expected a table of factors ([[scenarios.sets.<name>]])", node_text(node));
  if (const auto* s = t->get("samples")) {
    const auto n = require_integer(*s, origin, path + ".samples");
    if (n < 1 || n > static_cast<std::int64_t>(max_scenarios))
      refuse(where(origin, *s), path + ".samples", "1 <= samples <= 1000000", node_text(*s));
    axis.random = true;
    axis.samples = static_cast<std::size_t>(n);
  }
  if (const auto* s = t->get("seed")) {
    if (!axis.random) refuse(where(origin, *s), path + ".seed", "seed only in a random axis (with samples)", node_text(*s));
    const auto seed = require_integer(*s, origin, path + ".seed");
    if (seed < 0) refuse(where(origin, *s), path + ".seed", "seed >= 0", node_text(*s));
    axis.seed = static_cast<std::uint64_t>(seed);
  }
  for (const auto& [k, v] : *t) {
    const std::string key(k.str());
    if (key == "samples" || key == "seed") continue;
    ScenarioFactor f;
    f.info = find_factor(key);
    f.name = key;
    f.at = where(origin, v);
    f.path = path + "." + key;
    if (!f.info) refuse(f.at, f.path, "unknown factor: " + known_factors(), node_text(v));
    if (axis.random) parse_random_factor(f, v, origin);
    else parse_fixed_factor(f, v, origin);
    axis.factors.push_back(std::move(f));
  }
  if (axis.factors.empty()) refuse(axis.at, path, "an axis varies at least one factor", "an empty table");
  if (axis.random) {
    axis.length = axis.samples;
  } else {
    axis.length = axis.factors.front().length();
    for (const ScenarioFactor& f : axis.factors)
      if (f.length() != axis.length)
        refuse(f.at, f.path, "factors of one axis are zipped: equal lengths (" + std::to_string(axis.length) + ")",
               std::to_string(f.length()) + " values");
  }
  return axis;
}

}  // namespace

namespace {

// [scenarios.disturbances]: named disturbance profiles ("study" reserved).
void parse_profiles(const toml::node& v, const std::string& origin, ScenarioSetSpec& spec) {
  const auto* t = v.as_table();
  if (!t) refuse(where(origin, v), "scenarios.disturbances", "expected a table of named profiles", node_text(v));
  for (const auto& [name, profile] : *t) {
    const std::string path = "scenarios.disturbances." + std::string(name.str());
    const auto* arr = profile.as_array();
    if (!arr) refuse(where(origin, profile), path, "expected an array of terms ([] for none)", node_text(profile));
    std::vector<DisturbanceTerm> terms;
    for (const auto& term : *arr) terms.push_back(parse_disturbance_term(term, origin, path));
    if (name.str() == "study")
      refuse(where(origin, profile), path, "'study' is reserved for the [[disturbance]] list", "study");
    spec.profiles[std::string(name.str())] = std::move(terms);
  }
}

// [scenarios.rigs]: named rigs ("study" and "ideal" reserved).
void parse_rigs(const toml::node& v, const std::string& origin, ScenarioSetSpec& spec) {
  const auto* t = v.as_table();
  if (!t) refuse(where(origin, v), "scenarios.rigs", "expected a table of named rigs", node_text(v));
  for (const auto& [name, profile] : *t) {
    const std::string path = "scenarios.rigs." + std::string(name.str());
    const auto* rig = profile.as_table();
    if (!rig) refuse(where(origin, profile), path, "expected a table of [rig] keys", node_text(profile));
    if (name.str() == "study" || name.str() == "ideal")
      refuse(where(origin, profile), path, "'study' and 'ideal' are reserved rig names", std::string(name.str()));
    spec.rigs[std::string(name.str())] = parse_rig_profile(*rig, origin, path);
  }
}

// [[scenarios.sets.<name>]]: each set's axes; a factor in one axis only; at most
// max_scenarios scenarios per set.
void parse_sets(const toml::node& v, const std::string& origin, ScenarioSetSpec& spec) {
  const auto* t = v.as_table();
  if (!t) refuse(where(origin, v), "scenarios.sets", "expected a table of sets ([[scenarios.sets.<name>]])", node_text(v));
  for (const auto& [name, axes] : *t) {
    NamedScenarioSet set;
    set.name = std::string(name.str());
    set.at = where(origin, axes);
    const std::string path = "scenarios.sets." + set.name;
    const auto* arr = axes.as_array();
    if (!arr) refuse(set.at, path, "expected an array of axes ([[" + path + "]])", node_text(axes));
    for (std::size_t i = 0; i < arr->size(); ++i)
      set.axes.push_back(parse_axis(*arr->get(i), origin, path + "[" + std::to_string(i) + "]"));
    // A factor may be varied by one axis only; x1 and x1_deg exclude each other.
    std::vector<std::string> seen;
    for (const ScenarioAxis& a : set.axes)
      for (const ScenarioFactor& f : a.factors) {
        std::string n = f.name;
        if (n == "x1_deg") n = "x1";
        if (std::find(seen.begin(), seen.end(), n) != seen.end())
          refuse(f.at, f.path, "each factor in one axis of a set only (x1 and x1_deg count as one)", node_text(v));
        seen.push_back(n);
      }
    double size = 1.0;
    for (const ScenarioAxis& a : set.axes) size *= static_cast<double>(a.length);
    if (size > static_cast<double>(max_scenarios))
      refuse(set.at, path, "at most 1000000 scenarios per set", number_text(size));
    spec.sets.push_back(std::move(set));
  }
}

// The names the sets use exist: rigs and disturbance profiles, and the default set.
void check_references(const ScenarioSetSpec& spec) {
  for (const NamedScenarioSet& set : spec.sets)
    for (const ScenarioAxis& a : set.axes)
      for (const ScenarioFactor& f : a.factors)
        for (const std::string& n : f.names)
          if (f.info->key == FactorKey::rig) {
            if (n == "study" || n == "ideal" || spec.rigs.contains(n)) continue;
            std::string known = "a rig of [scenarios.rigs], \"study\" or \"ideal\" (known:";
            for (const auto& [r, _] : spec.rigs) known += " " + r;
            refuse(f.at, f.path, known + ")", '"' + n + '"');
          } else if (n != "study" && !spec.profiles.contains(n)) {
            std::string known = "a profile of [scenarios.disturbances] or \"study\" (known:";
            for (const auto& [p, _] : spec.profiles) known += " " + p;
            refuse(f.at, f.path, known + ")", '"' + n + '"');
          }
  if (spec.default_name) {
    const bool found = std::any_of(spec.sets.begin(), spec.sets.end(),
                                   [&](const NamedScenarioSet& s) { return s.name == *spec.default_name; });
    if (!found) refuse(spec.default_at, "scenarios.default", "the name of a set in [scenarios.sets]", '"' + *spec.default_name + '"');
  }
}

}  // namespace

ScenarioSetSpec parse_scenarios_section(const toml::table& section, const std::string& origin) {
  ScenarioSetSpec spec;
  spec.origin = origin;
  for (const auto& [k, v] : section) {
    const std::string key(k.str());
    if (key == "default") {
      spec.default_name = require_string(v, origin, "scenarios.default");
      spec.default_at = where(origin, v);
    } else if (key == "disturbances") {
      parse_profiles(v, origin, spec);
    } else if (key == "rigs") {
      parse_rigs(v, origin, spec);
    } else if (key == "sets") {
      parse_sets(v, origin, spec);
    } else if (key == "seed") {
      // The problem seed: read (and checked) by parse_study, before the noise terms.
    } else {
      refuse(where(origin, v), "scenarios." + key, "known keys: seed, default, disturbances, rigs, sets", node_text(v));
    }
  }
  check_references(spec);
  return spec;
}

}  // namespace smctune
