#pragma once
// The one type-erased edge of the tuner: what it minimises. A TuningCost maps
// a controller to a scalar cost and the aggregated objectives that make it up (logged
// with every evaluation). In `smctune tune` it is the study's weighted objective over
// its scenario set (src/evaluate/); tests use toy functions.
//
// Contract: evaluate() is deterministic (same controller => same bits) and may be called
// from the optimising thread only (it may itself run in parallel). It may return a
// non-finite cost (the tuner substitutes [tune].nonfinite_cost before NLopt sees it) or
// throw (the tuner stops the run through force_stop and reports it after optimize()).
//
// evaluate_many (optional) evaluates several controllers at once, outcome i being what
// evaluate(controllers[i]) returns or throws, the same bits: the tuner's pagmo stages
// hand it whole generations (tune/generation_replay.hpp). It may throw instead: the
// tuner then evaluates each controller alone. Empty: one at a time. Called from the
// optimising thread only, as evaluate().
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "sim/simulation.hpp"

namespace smctune {

struct CostSample {
  double cost = 0.0;
  std::vector<double> objectives;   // one per TuningCost::objective_names, same order
  std::vector<double> constraints;  // one per TuningCost::constraint_names: g_i, holds iff
                                    // g_i <= 0 (requirements scaled by their limits)
};

/// One controller's result in evaluate_many: the sample, or what evaluate() threw.
struct CostOutcome {
  CostSample sample;
  std::exception_ptr error;  // null: `sample` holds
};

struct TuningCost {
  std::vector<std::string> objective_names;
  std::vector<std::string> constraint_names;  // empty: unconstrained (src/tune/requirement_constraints.hpp)
  std::function<CostSample(const ControllerSpec&)> evaluate;
  std::function<std::vector<CostOutcome>(const std::vector<ControllerSpec>&)> evaluate_many;
};

}  // namespace smctune
