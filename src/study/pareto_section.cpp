// [pareto] -> ParetoSettings (tune/pareto_settings.hpp): types here, rules in Validate().
#include "study/section_input.hpp"
#include "study/sections.hpp"

namespace smctune {

using namespace section_input;

ParetoSettings parse_pareto_section(const toml::table& section, const std::string& origin) {
  ParetoSettings s;
  for (const auto& [k, v] : section) {
    const std::string key(k.str());
    const std::string at = where(origin, v);
    if (key == "speed" || key == "chattering") {
      (key == "speed" ? s.speed : s.chattering) = require_string(v, origin, "pareto." + key);
    } else if (key == "weights") {
      const toml::array* list = v.as_array();
      if (!list) refuse(at, "pareto.weights", "an array of at least 2 numbers in [0, 1]", node_text(v));
      for (const auto& e : *list) s.weights.push_back(require_number(e, origin, "pareto.weights"));
    } else {
      refuse(at, "pareto." + key, "unknown key in [pareto] (known: speed, chattering, weights)", node_text(v));
    }
  }
  refuse_violation(s.Validate(), section, origin, "pareto.");
  return s;
}

}  // namespace smctune
