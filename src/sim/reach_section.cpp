#include "sim/reach_section.hpp"

#include <cmath>
#include <sstream>

#include "study/section_input.hpp"
#include "study/study_error.hpp"

namespace smctune {

namespace {

using section_input::where;
inline std::string text_of(const toml::node& node) { return section_input::node_text(node); }

[[noreturn]] void refuse(const std::string& at, const std::string& key, const std::string& rule, const std::string& got) {
  throw StudyError(at + ": key 'reach." + key + "': rule " + rule + ", got " + got);
}

double number(const toml::node& node, const std::string& at, const std::string& key) {
  if (auto d = node.value_exact<double>()) return *d;
  if (auto i = node.value_exact<std::int64_t>()) return static_cast<double>(*i);
  refuse(at, key, "expected a number", text_of(node));
}

}  // namespace

ReachSection parse_reach_section(const toml::table* section, const std::string& origin) {
  ReachSection out;
  if (!section) return out;
  for (const auto& [k, node] : *section) {
    const std::string key(k.str());
    const std::string at = where(origin, node);
    if (key == "s0") {
      const toml::array* list = node.as_array();
      if (!list || list->empty()) refuse(at, key, "expected a non-empty array of finite numbers", text_of(node));
      out.s0.clear();
      for (const auto& e : *list) {
        const double v = number(e, where(origin, e), key);
        if (!std::isfinite(v)) refuse(where(origin, e), key, "finite s0", text_of(e));
        out.s0.push_back(v);
      }
    } else if (key == "eta") {
      const double v = number(node, at, key);
      if (!(v > 0.0 && v <= 0.1)) refuse(at, key, "0 < eta <= 0.1", text_of(node));
      out.simulation.eta = v;
    } else if (key == "h_max") {
      const double v = number(node, at, key);
      if (!(v > 0.0) || !std::isfinite(v)) refuse(at, key, "h_max > 0 (s)", text_of(node));
      out.simulation.h_max = v;
    } else if (key == "threshold") {
      const double v = number(node, at, key);
      if (!(v > 0.0) || !std::isfinite(v)) refuse(at, key, "threshold > 0", text_of(node));
      out.simulation.threshold = v;
    } else {
      refuse(at, key, "unknown key in [reach] (known: s0, eta, h_max, threshold)", text_of(node));
    }
  }
  return out;
}

void validate_reach_section(const toml::table& section, const std::string& origin) {
  (void)parse_reach_section(&section, origin);
}

}  // namespace smctune
