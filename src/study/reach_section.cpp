// [reach] -> ReachSettings (sim/reach_settings.hpp): types here, rules in Validate().
#include "study/section_input.hpp"
#include "study/sections.hpp"

namespace smctune {

using namespace section_input;

ReachSettings parse_reach_section(const toml::table& section, const std::string& origin) {
  ReachSettings out;
  const auto refuse_reach = [&](const toml::node& at, const std::string& key, const std::string& rule) {
    refuse(where(origin, at), "reach." + key, rule, node_text(at));
  };
  for (const auto& [k, node] : section) {
    const std::string key(k.str());
    const auto number = [&](const toml::node& n) { return require_number(n, origin, "reach." + key); };
    if (key == "s0") {
      const toml::array* list = node.as_array();
      if (!list || list->empty()) refuse_reach(node, key, "expected a non-empty array of finite numbers");
      out.s0.clear();
      for (const auto& e : *list) out.s0.push_back(number(e));
    } else if (key == "eta") {
      out.simulation.eta = number(node);
    } else if (key == "h_max") {
      out.simulation.h_max = number(node);
    } else if (key == "threshold") {
      out.simulation.threshold = number(node);
    } else {
      refuse_reach(node, key, "unknown key in [reach] (known: s0, eta, h_max, threshold)");
    }
  }
  if (auto broken = out.Validate()) {
    const toml::node* at = section.get(broken->key);
    if (broken->key == "s0" && at && at->as_array())  // the first non-finite element
      for (const auto& e : *at->as_array())
        if (auto v = number_of(e); v && !std::isfinite(*v)) at = &e;
    refuse(where(origin, at ? *at : static_cast<const toml::node&>(section)), "reach." + broken->key, broken->rule,
           at ? node_text(*at) : broken->value);
  }
  return out;
}

}  // namespace smctune
