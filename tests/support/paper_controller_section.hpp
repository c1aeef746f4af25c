#pragma once
// The [controller] table of the paper's PDPRL gains, as the test studies write it (the
// baseline and the search's start of every small tuning study in the tests).
#include <string>

namespace smctune::test {

inline std::string paper_controller_section() {
  return R"([controller]
laws = ["pdprl"]
k = 2.0
k1 = 2.0
k2 = 6.0
eps1 = 5.0
eps2 = 5.0
alpha1 = 0.3
alpha2 = 1.7
beta1 = 1.6
beta2 = 0.4
lambda1 = 5.0
lambda2 = 0.8
gamma1 = 1.05
gamma2 = 1.05
p = 0.6
phi_s = 3.0
)";
}

}  // namespace smctune::test
