#pragma once
// One decision of the tuning problem answered as `smctune cost` answers it (docs/cli.md
// "cost"; the Python module's cost callable, docs/python.md, answers with the same
// function): the weighted cost J and the requirement constraints g_i at the controller of
// the unit-box point y, every non-finite value replaced by [tune].nonfinite_cost as the
// tuner records it (a NaN constraint would otherwise count as met), the violation
// v = sum max(0, g_i) and phi, the feasibility-first scalar tune's unconstrained stages
// minimise (tune/feasibility_ranking.hpp).
#include <span>
#include <string_view>
#include <vector>

#include "evaluate/requirements.hpp"
#include "tune/tune_study.hpp"
#include "tune/tuning_cost.hpp"

namespace smctune {

struct CostPoint {
  double cost = 0.0;                // J, finite
  std::vector<double> constraints;  // g_i, one per requirement limit, finite; g_i <= 0 holds
  double violation = 0.0;           // sum max(0, g_i)
  bool feasible = true;             // violation == 0
  double phi = 0.0;                 // J without requirements; else J / (1 + J) when feasible, 1 + v otherwise
};

/// `cost` (tuning_cost(problem, limits)) at problem.space.controller(y). `y`: the
/// space's dimension() numbers in [0, 1], which the caller has checked (stdin's rules:
/// report/cost_input.hpp). Runs the tuning set's evaluator (in parallel; call it from one
/// thread at a time, TuningCost's contract). Throws what the evaluation throws.
CostPoint evaluate_cost_point(const TuneProblem& problem, const std::vector<ResolvedLimit>& limits,
                              const TuningCost& cost, std::span<const double> y);

/// Throws StudyError when `problem` keeps the continuity constraint as an equality ([tune]
/// constraint = "equality"): an answer has no equality residual to hand back. `who` names
/// the caller in the message ("`smctune cost`").
void check_black_box_problem(const TuneProblem& problem, std::string_view who);

}  // namespace smctune
