#include "control/reaching_law.hpp"

namespace smctune {

std::string_view to_string(LawKind kind) {
  switch (kind) {
    case LawKind::fprl: return "fprl";
    case LawKind::dprl: return "dprl";
    case LawKind::pdprl: return "pdprl";
  }
  return "?";
}

std::vector<std::string> law_kind_names() {
  std::vector<std::string> names;
  for (LawKind k : {LawKind::fprl, LawKind::dprl, LawKind::pdprl}) names.emplace_back(to_string(k));
  return names;
}

std::optional<LawKind> parse_law_kind(std::string_view name) {
  for (LawKind k : {LawKind::fprl, LawKind::dprl, LawKind::pdprl})
    if (to_string(k) == name) return k;
  return std::nullopt;
}

}  // namespace smctune
