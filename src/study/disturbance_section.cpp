// Disturbance terms in TOML: the study's [[disturbance]] list and the profiles of
// [scenarios.disturbances] share this reader and DisturbanceTerm::Validate's rules.
//   { type = "constant", value } | { type = "step", value, t_step }
//   | { type = "sine", amplitude, omega, phase } | { type = "noise", rms, omega_c, components, seed }
#include <climits>
#include <cmath>

#include "study/section_input.hpp"
#include "study/sections.hpp"

namespace smctune {

using namespace section_input;

DisturbanceTerm parse_disturbance_term(const toml::node& node, const std::string& origin, const std::string& path) {
  const auto* t = node.as_table();
  if (!t) refuse(where(origin, node), path, "expected a table {type = ..., ...}", node_text(node));
  DisturbanceTerm term;
  term.seed = 0;                 // 0: from the study's seed (the caller derives it)
  term.seed_from_study = true;
  const auto* type = t->get("type");
  if (!type) refuse(where(origin, node), path + ".type", "required: one of {constant, step, sine, noise}", "nothing");
  const std::string kind = require_string(*type, origin, path + ".type");
  if (kind == "constant") term.kind = DisturbanceTerm::Kind::constant;
  else if (kind == "step") term.kind = DisturbanceTerm::Kind::step;
  else if (kind == "sine") term.kind = DisturbanceTerm::Kind::sine;
  else if (kind == "noise") term.kind = DisturbanceTerm::Kind::noise;
  else refuse(where(origin, *type), path + ".type", "one of {constant, step, sine, noise}", node_text(*type));
  using K = DisturbanceTerm::Kind;
  for (const auto& [k, v] : *t) {
    const std::string key(k.str());
    const std::string full = path + "." + key;
    if (key == "type") continue;
    const auto number = [&] { return require_number(v, origin, full); };
    if (key == "value" && (term.kind == K::constant || term.kind == K::step)) term.value = number();
    else if (key == "t_step" && term.kind == K::step) term.t_step = number();
    else if (key == "amplitude" && term.kind == K::sine) term.amplitude = number();
    else if (key == "omega" && term.kind == K::sine) term.omega = number();
    else if (key == "phase" && term.kind == K::sine) term.phase = number();
    else if (key == "rms" && term.kind == K::noise) term.rms = number();
    else if (key == "omega_c" && term.kind == K::noise) term.omega_c = number();
    else if (key == "components" && term.kind == K::noise) {
      const auto c = require_integer(v, origin, full);
      if (c < 1 || c > 100000) refuse(where(origin, v), full, "1 <= components <= 100000", node_text(v));
      term.components = static_cast<int>(c);
    } else if (key == "seed" && term.kind == K::noise) {
      const auto c = require_integer(v, origin, full);
      if (c < 0) refuse(where(origin, v), full, "seed >= 0", node_text(v));
      term.seed = static_cast<std::uint64_t>(c);
      term.seed_from_study = false;
    } else {
      refuse(where(origin, v), full, "unknown key for a " + to_string(term.kind) + " term", node_text(v));
    }
  }
  if (auto broken = term.Validate()) {
    const toml::node* at = t->get(broken->key);
    refuse(where(origin, at ? *at : node), path + "." + broken->key, broken->rule, at ? node_text(*at) : broken->value);
  }
  return term;
}

std::vector<DisturbanceTerm> parse_disturbance_list(const toml::node& node, const std::string& origin) {
  const auto* array = node.as_array();
  if (!array) refuse(where(origin, node), "disturbance", "expected an array of tables ([[disturbance]])", node_text(node));
  std::vector<DisturbanceTerm> terms;
  for (const auto& entry : *array) terms.push_back(parse_disturbance_term(entry, origin, "disturbance"));
  return terms;
}

}  // namespace smctune
