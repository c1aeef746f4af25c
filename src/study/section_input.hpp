#pragma once
// Reading study sections (the core ones and the modules' [reach], [fit], [scenarios],
// [objective], [tune]) with one refusal format (util/study_error.hpp):
//   file:line:col: key 'section.key': rule <rule>, got <value>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include <toml++/toml.h>

#include "objectives/objective_catalog.hpp"
#include "util/study_error.hpp"
#include "util/rule_violation.hpp"
#include "util/number_text.hpp"

namespace smctune::section_input {

/// file:line:column of a node. The file is the one the node was parsed from (a study
/// that extends a base holds nodes of several files, study/study_inheritance.hpp);
/// `origin` only when the node carries no path (built in code).
inline std::string where(const std::string& origin, const toml::source_region& region) {
  std::ostringstream os;
  os << (region.path && !region.path->empty() ? *region.path : origin) << ':' << region.begin.line << ':'
     << region.begin.column;
  return os.str();
}

inline std::string where(const std::string& origin, const toml::node& node) { return where(origin, node.source()); }

[[noreturn]] inline void refuse(const std::string& at, const std::string& key, const std::string& rule,
                                const std::string& got) {
  throw StudyError(at + ": key '" + key + "': rule " + rule + ", got " + got);
}

// The value as a refusal echoes it; a string longer than 256 characters is cut there
// ("... (N characters)"), so that no message repeats a huge input.
inline std::string node_text(const toml::node& node) {
  std::ostringstream os;
  os.precision(17);
  if (node.is_string()) {
    const std::string s = *node.value<std::string>();
    os << '"' << (s.size() <= 256 ? s : s.substr(0, 256) + "... (" + std::to_string(s.size()) + " characters)") << '"';
  } else if (node.is_table()) os << "a table";
  else if (node.is_array()) os << "an array";
  else if (auto d = node.value_exact<double>()) os << *d;
  else if (auto i = node.value_exact<std::int64_t>()) os << *i;
  else if (auto b = node.value_exact<bool>()) os << (*b ? "true" : "false");
  else os << "a value";
  return os.str();
}

/// The rule a key naming an objective breaks: "a known objective (name, name, ...)", in
/// catalogue order ([objective.terms] and [requirements] keys).
inline std::string known_objectives() {
  std::string s = "a known objective (";
  bool first = true;
  for (const auto& o : objective_catalog()) {
    s += (first ? "" : ", ") + std::string(o.name);
    first = false;
  }
  return s + ")";
}

using smctune::number_text;  // util/number_text.hpp

/// A TOML integer or float as double; nothing for any other node.
inline std::optional<double> number_of(const toml::node& node) {
  if (auto d = node.value_exact<double>()) return *d;
  if (auto i = node.value_exact<std::int64_t>()) return static_cast<double>(*i);
  return std::nullopt;
}

/// The finite number at `node` or a refusal naming `key` (TOML's inf and nan are refused
/// wherever a real is read: no setting of a run is unbounded).
inline double require_number(const toml::node& node, const std::string& origin, const std::string& key) {
  if (auto v = number_of(node)) {
    if (std::isfinite(*v)) return *v;
    refuse(where(origin, node), key, "a finite number", node_text(node));
  }
  refuse(where(origin, node), key, "expected a number", node_text(node));
}
inline std::int64_t require_integer(const toml::node& node, const std::string& origin, const std::string& key) {
  if (auto v = node.value_exact<std::int64_t>()) return *v;
  refuse(where(origin, node), key, "expected an integer", node_text(node));
}

inline std::string require_string(const toml::node& node, const std::string& origin, const std::string& key) {
  if (auto v = node.value_exact<std::string>()) return *v;
  refuse(where(origin, node), key, "expected a string", node_text(node));
}

/// Refuses a settings struct's broken rule (Validate()) at the node of its key inside
/// `section` (the first path component), else at the section: key prefix + key, rule,
/// and the value as written there (else as Validate formatted it). Nothing when valid.
inline void refuse_violation(const Validation& broken, const toml::table& section, const std::string& origin,
                             const std::string& prefix) {
  if (!broken) return;
  const std::string head = broken->key.substr(0, broken->key.find_first_of(".["));
  const toml::node* at = section.get(head);
  const bool exact = at && head == broken->key && !at->is_table() && !at->is_array();
  refuse(where(origin, at ? *at : static_cast<const toml::node&>(section)), prefix + broken->key, broken->rule,
         exact ? node_text(*at) : broken->value);
}

}  // namespace smctune::section_input
