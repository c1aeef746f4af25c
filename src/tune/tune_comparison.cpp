#include "tune/tune_comparison.hpp"

#include <cmath>

#include "objectives/objective_catalog.hpp"

namespace smctune {
namespace {

// -1: a worse than b, 0: equal, +1: a better, for the given direction.
int compare(double tuned, double baseline, bool lower_is_better) {
  if (tuned == baseline) return 0;
  return (tuned < baseline) == lower_is_better ? 1 : -1;
}

SetChange set_change(const SetComparison& c) {
  SetChange s;
  s.set = c.evaluator->scenario_set().name;
  s.role = c.role;
  s.baseline = &c.baseline;
  s.tuned = &c.tuned;
  s.tuned_check = &c.tuned_check;
  const auto catalog = objective_catalog();
  int better = 0;
  for (std::size_t k = 0; k < objective_count; ++k) {
    const bool lower = catalog[k].direction == Direction::lower_is_better;
    const double b = c.baseline.aggregated[k].mean, t = c.tuned.aggregated[k].mean;
    const int order = compare(t, b, lower);
    if (order < 0) s.worse_on.push_back(std::string(catalog[k].name));
    if (order > 0) ++better;
    s.objectives.push_back({k, b, t, directed_improvement(b, t, lower)});
  }
  for (std::size_t i = 0; i < c.tuned_check.margins.size(); ++i) {
    const RequirementMargin& t = c.tuned_check.margins[i];
    const RequirementMargin& b = c.baseline_check.margins[i];
    const bool lower = t.limit.sense == LimitSense::at_most;
    const int order = compare(t.value, b.value, lower);
    if (order < 0) s.worse_on.push_back("requirement " + t.limit.label());
    if (order > 0) ++better;
    s.requirements.push_back({b, t, directed_improvement(b.value, t.value, lower)});
  }
  s.dominates = s.worse_on.empty() && better > 0;
  return s;
}

}  // namespace

double directed_improvement(double baseline, double tuned, bool lower_is_better) {
  const double sign = lower_is_better ? 1.0 : -1.0;
  if (baseline == 0.0) return tuned == 0.0 ? 0.0 : (sign * tuned > 0.0 ? -1.0 : 1.0);
  return sign * (baseline - tuned) / std::abs(baseline);
}

std::vector<SetChange> compare_with_baseline(const TuneStudyResult& result) {
  std::vector<SetChange> sets;
  for (const SetComparison* c : {&result.tuning, result.heldout ? &*result.heldout : nullptr,
                                 result.heldout_ideal ? &*result.heldout_ideal : nullptr,
                                 result.heldout_same_estimator ? &*result.heldout_same_estimator : nullptr})
    if (c) sets.push_back(set_change(*c));
  return sets;
}

}  // namespace smctune
