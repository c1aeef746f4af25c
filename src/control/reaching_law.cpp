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

}  // namespace smctune
