#include "tune/parallel_cost.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace smctune {

std::function<std::vector<CostOutcome>(const std::vector<ControllerSpec>&)> evaluate_in_parallel(
    std::function<CostSample(const ControllerSpec&)> evaluate) {
  return [evaluate = std::move(evaluate)](const std::vector<ControllerSpec>& controllers) {
    std::vector<CostOutcome> outcomes(controllers.size());
    // Grain 1: one task per candidate, whose scenarios are tasks of their own.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, controllers.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        try {
          outcomes[i].sample = evaluate(controllers[i]);
        } catch (...) {
          outcomes[i].error = std::current_exception();
        }
      }
    });
    return outcomes;
  };
}

}  // namespace smctune
