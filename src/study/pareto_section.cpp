// [pareto] -> ParetoSettings (tune/pareto_settings.hpp): types here, rules in Validate().
#include "study/section_input.hpp"
#include "study/sections.hpp"

namespace smctune {

using namespace section_input;

namespace {

const toml::array& require_array(const toml::node& v, const std::string& at, const std::string& key,
                                 const std::string& rule) {
  const toml::array* list = v.as_array();
  if (!list) refuse(at, key, rule, node_text(v));
  return *list;
}

}  // namespace

ParetoSettings parse_pareto_section(const toml::table& section, const std::string& origin) {
  ParetoSettings s;
  for (const auto& [k, v] : section) {
    const std::string key(k.str());
    const std::string full = "pareto." + key;
    const std::string at = where(origin, v);
    if (key == "speed" || key == "chattering") {
      (key == "speed" ? s.speed : s.chattering) = require_string(v, origin, full);
    } else if (key == "weights") {
      s.weights.clear();
      for (const auto& e : require_array(v, at, full, "an array of at least 2 numbers in [0, 1]"))
        s.weights.push_back(require_number(e, origin, full));
    } else if (key == "laws") {
      s.laws.clear();
      for (const auto& e : require_array(v, at, full, "an array of law names (fprl, dprl, pdprl)")) {
        const std::string name = require_string(e, origin, full);
        const auto law = parse_law_kind(name);
        if (!law) refuse(where(origin, e), full, "one of fprl, dprl, pdprl", '"' + name + '"');
        s.laws.push_back(*law);
      }
    } else if (key == "methods") {
      s.methods.clear();
      for (const auto& e : require_array(v, at, full, "an array of method names (nsga2, moead, epsilon, weighted)")) {
        const std::string name = require_string(e, origin, full);
        const auto method = parse_pareto_method(name);
        if (!method) refuse(where(origin, e), full, "one of nsga2, moead, epsilon, weighted", '"' + name + '"');
        s.methods.push_back(*method);
      }
    } else if (key == "budget") {
      s.budget = static_cast<long>(require_integer(v, origin, full));
    } else if (key == "population" || key == "epsilon_points") {
      const std::int64_t n = require_integer(v, origin, full);
      if (n < 0 || n > 1000000) refuse(at, full, "an integer in [0, 1e6]", node_text(v));
      (key == "population" ? s.population : s.epsilon_points) = static_cast<int>(n);
    } else if (key == "epsilon_margin") {
      s.epsilon_margin = require_number(v, origin, full);
    } else if (key == "reference") {
      const toml::array& list = require_array(v, at, full, "[speed, chattering]: two numbers > 0 (objective units)");
      if (list.size() != 2) refuse(at, full, "[speed, chattering]: two numbers > 0 (objective units)", node_text(v));
      s.reference = std::array<double, 2>{require_number(list[0], origin, full), require_number(list[1], origin, full)};
    } else {
      refuse(at, full,
             "unknown key in [pareto] (known: speed, chattering, laws, methods, budget, population, epsilon_points, "
             "epsilon_margin, weights, reference)",
             node_text(v));
    }
  }
  refuse_violation(s.Validate(), section, origin, "pareto.");
  return s;
}

}  // namespace smctune
