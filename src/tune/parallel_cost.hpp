#pragma once
// TuningCost::evaluate_many from a thread-safe evaluate: the controllers spread over TBB
// tasks (each evaluation spreads its own scenarios: nested tasks, stolen by idle threads,
// so candidates x scenarios is one pool), outcome i written to slot i. The outcomes are
// the same bits at any thread count, since each is evaluate()'s own result.
//
// Only for an evaluate that may run on several threads at once (the Evaluator in one
// process); with several MPI ranks rank 0's evaluations are collective exchanges and
// must stay one at a time (evaluate/rank_distribution.hpp).
#include <functional>
#include <vector>

#include "tune/tuning_cost.hpp"

namespace smctune {

std::function<std::vector<CostOutcome>(const std::vector<ControllerSpec>&)> evaluate_in_parallel(
    std::function<CostSample(const ControllerSpec&)> evaluate);

}  // namespace smctune
