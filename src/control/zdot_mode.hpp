#pragma once
// How the controller treats z' (z depends on u through s2', docs/model.md):
//   neglect  z quasi-static: u = -[c x2 + f1 + d_hat + R(s1)] / b1
//   exact    the algebraic loop solved in closed form:
//            u = -[c x2 - c q g2 + f1 + d_hat + R(s1)] / (b1 - c q b2)
// The printed (29) drops the leading minus; (12) has it. Both modes here enforce
// s1' = -R(s1) (exactly for `exact`, when d_hat = d).
#include <string_view>

namespace smctune {

enum class ZdotMode { neglect, exact };

std::string_view to_string(ZdotMode mode);

}  // namespace smctune
