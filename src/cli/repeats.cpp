#include "cli/repeats.hpp"

#include <cstdio>
#include <iostream>

#include "report/repeats_report.hpp"
#include "report/run_report.hpp"

namespace smctune::cli {

void add_repeats_option(CLI::App& command, int& repeats) {
  command
      .add_option("--repeats", repeats,
                  "search the same problem with R search seeds (S, S + 1, ...; the problem seed stays) and report each "
                  "method's mean and 95 % interval; the first repeat is this folder's run, the others go to "
                  "repeats/seed-<s>/")
      ->type_name("R")
      ->check(CLI::Range(1, 1000));
}

std::string repeat_folder(std::uint64_t search_seed) { return "repeats/seed-" + std::to_string(search_seed); }

namespace {

void print_repeats(const RepeatSummary& summary, const std::filesystem::path& out_dir) {
  std::printf("\n%s over %zu search seeds (problem seed %llu; %s is better; 95 %% Student t interval of the mean)\n",
              summary.measure.c_str(), summary.series.empty() ? std::size_t{0} : summary.series.front().runs.size(),
              static_cast<unsigned long long>(summary.scenario_seed), summary.higher_is_better ? "higher" : "lower");
  std::printf("%-6s %-9s %12s %12s %25s\n", "group", "method", "mean", "std. dev.", "95 % interval");
  for (const RepeatSeries& s : summary.series) {
    char interval[64] = "- (one repeat)";
    if (s.interval.spread_known) std::snprintf(interval, sizeof interval, "[%.6g, %.6g]", s.interval.lower, s.interval.upper);
    std::printf("%-6s %-9s %12.6g %12.6g %25s\n", s.group.c_str(), s.method.c_str(), s.interval.mean,
                s.interval.standard_deviation, interval);
  }
  for (const RepeatComparison& c : summary.comparisons)
    if (c.order != IntervalOrder::overlapping) {
      const RepeatSeries& a = summary.series[c.a];
      const RepeatSeries& b = summary.series[c.b];
      const bool a_better = c.order == IntervalOrder::better;
      std::printf("%s: %s better than %s (intervals separate)\n", a.group.c_str(), (a_better ? a : b).method.c_str(),
                  (a_better ? b : a).method.c_str());
    }
  std::printf("wrote %s/repeats.json, repeats.csv\n", out_dir.string().c_str());
}

}  // namespace

CommonOptions repeat_options(const CommonOptions& common, const std::filesystem::path& main_dir, std::uint64_t seed,
                             int r) {
  CommonOptions repeat = common;
  repeat.seed = seed + static_cast<std::uint64_t>(r);
  repeat.seed_given = true;
  repeat.no_report = true;
  repeat.json = false;
  repeat.out_dir = (main_dir / repeat_folder(repeat.seed)).string();
  return repeat;
}

void finish_repeats(RepeatSummary& summary, const CommonOptions& common, const std::filesystem::path& main_dir,
                    const nlohmann::json& first_document) {
  summarise_repeats(summary);
  write_repeats(main_dir, summary);
  if (!common.no_report) write_folder_report(main_dir);
  if (common.json) {
    nlohmann::json d = first_document;
    d["repeats"] = repeats_json(summary);
    std::cout << d.dump(2) << '\n';
  } else {
    print_repeats(summary, main_dir);
  }
  std::fflush(stdout);
}

}  // namespace smctune::cli
