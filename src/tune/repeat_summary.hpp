#pragma once
// `--repeats R` of tune and pareto: the same problem searched with R search seeds
// (S, S + 1, ..., S + R - 1; the problem seed stays), and for each method the mean and 95 %
// interval of its figure over the repeats (tune: the best cost J, lower is better; pareto:
// the hypervolume of each law's and each (law, method)'s front, higher is better).
// The series of one group (the methods of one law; pareto's group "laws": the laws' fronts)
// are compared pairwise by compare_intervals: "better" only
// where the intervals separate (tune/mean_interval.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "tune/mean_interval.hpp"

namespace smctune {

struct RepeatRun {
  std::uint64_t search_seed = 0;
  std::string folder;      // the run's folder, relative to the main one ("." for the first)
  std::string status;      // e.g. feasible | infeasible | unconstrained (tune), "complete" (pareto)
  double value = 0.0;      // the figure of this repeat
};

struct RepeatSeries {
  std::string group;       // a law ("pdprl"), or the study's law for tune
  std::string method;      // "stages" (tune); "nsga2", "moead", "epsilon", "weighted"; in group "laws" a law
  std::vector<RepeatRun> runs;
  MeanInterval interval;   // over runs[].value
};

struct RepeatComparison {
  std::size_t a = 0, b = 0;  // series indices, same group
  IntervalOrder order = IntervalOrder::overlapping;  // a against b
};

struct RepeatSummary {
  std::string verb;        // tune | pareto
  std::string measure;     // "best cost" | "hypervolume"
  bool higher_is_better = false;
  std::uint64_t scenario_seed = 0;
  std::vector<RepeatSeries> series;
  std::vector<RepeatComparison> comparisons;  // every pair of one group, a < b
};

/// Fills each series' interval and the pairwise comparisons within each group. A method whose repeats all give the same value (a
/// deterministic search) has a zero-width interval: it is then ranked exactly, for this
/// problem.
void summarise_repeats(RepeatSummary& summary);

}  // namespace smctune
