#pragma once
// The NLopt algorithms `smctune tune` offers, by their NLopt names without the
// "NLOPT_" prefix, and what each one needs:
//
//   name          kind    needs a local   accepts an equality constraint
//   GN_DIRECT_L   global  no              no
//   GN_CRS2_LM    global  no              no
//   GN_ISRES      global  no              yes
//   GN_ESCH       global  no              no
//   GN_MLSL_LDS   global  yes             no
//   LN_BOBYQA     local   no              no
//   LN_COBYLA     local   no              yes
//   LN_NELDERMEAD local   no              no
//   LN_SBPLX      local   no              no
//   AUGLAG        wrapper yes             yes (penalty around the local solver)
//   AUGLAG_EQ     wrapper yes             yes (equalities by penalty, the rest by the local)
//
// and pagmo2's single-objective algorithms, run by the same tuner (src/tune/tuner.hpp):
//
//   cmaes         global  no              no   (CMA-ES, sigma0 = initial_step)
//   xnes          global  no              no   (exponential natural evolution strategies)
//   sade          global  no              no   (self-adaptive differential evolution)
//   pso           global  no              no   (particle swarm)
//
// Inequality constraints ([requirements], src/tune/tuner.hpp stage_takes_inequalities):
// GN_ISRES, LN_COBYLA, AUGLAG, and AUGLAG_EQ with local LN_COBYLA take them; every other
// stage ranks candidates feasibility-first (src/tune/feasibility_ranking.hpp).
//
// Only derivative-free algorithms: the cost is a simulation, it has no gradient.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <nlopt.hpp>

namespace smctune {

struct NloptAlgorithmInfo {
  std::string_view name;
  nlopt::algorithm id;
  bool global;           // searches the whole box (needs finite bounds), random unless DIRECT
  bool needs_local;      // GN_MLSL_LDS, AUGLAG, AUGLAG_EQ: a subsidiary local optimiser
  bool accepts_equality;
  bool pagmo = false;    // a pagmo2 algorithm (id unused)
};

/// Every algorithm offered, in the table's order.
std::span<const NloptAlgorithmInfo> nlopt_algorithms();

/// The algorithm called `name`, if offered.
const NloptAlgorithmInfo* find_nlopt_algorithm(std::string_view name);

/// Names of the offered algorithms satisfying a predicate, comma separated (messages).
std::string nlopt_algorithm_names(bool (*keep)(const NloptAlgorithmInfo&));

/// "a, b, c" of the algorithms that accept an equality constraint.
std::string equality_capable_algorithm_names();

}  // namespace smctune
