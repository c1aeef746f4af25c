#include "objectives/weighted_cost.hpp"

#include <cmath>
#include <stdexcept>

#include "objectives/failure_penalty.hpp"

namespace smctune {

double weighted_cost(const WeightedCost& cost, std::span<const double> term_aggregates, std::span<const double> scales,
                     std::size_t failures, std::size_t count) {
  if (term_aggregates.size() != cost.terms.size() || scales.size() != cost.terms.size())
    throw std::invalid_argument("weighted_cost: one aggregate and one scale per term expected");
  if (count == 0) throw std::invalid_argument("weighted_cost: no scenarios");
  double j = 0.0;
  for (std::size_t i = 0; i < cost.terms.size(); ++i) j += cost.terms[i].weight * term_aggregates[i] / scales[i];
  j += cost.failure_weight * static_cast<double>(failures) / static_cast<double>(count);
  return std::isfinite(j) ? j : failure_value_cap;
}

}  // namespace smctune
