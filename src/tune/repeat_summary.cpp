#include "tune/repeat_summary.hpp"

namespace smctune {

void summarise_repeats(RepeatSummary& summary) {
  for (RepeatSeries& s : summary.series) {
    std::vector<double> values;
    for (const RepeatRun& r : s.runs) values.push_back(r.value);
    s.interval = mean_interval(values);
  }
  summary.comparisons.clear();
  for (std::size_t a = 0; a < summary.series.size(); ++a)
    for (std::size_t b = a + 1; b < summary.series.size(); ++b)
      if (summary.series[a].group == summary.series[b].group)
        summary.comparisons.push_back(
            {a, b, compare_intervals(summary.series[a].interval, summary.series[b].interval, summary.higher_is_better)});
}

}  // namespace smctune
