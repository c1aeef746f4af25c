#pragma once
// What the report of a tune folder shows beyond the folder's own numbers: the tuning and
// held-out scenario sets resolved from the copied study, and the responses of the best,
// median and worst scenario of the tuning set re-simulated for the tuned and the baseline
// gains (docs/reports.md "tune"). Computed here; report/tune_run_report.cpp formats it.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/run_folder.hpp"
#include "scenario/scenario_set.hpp"
#include "sim/simulation.hpp"

namespace smctune {

/// One scenario of the tuning set run again with both gain sets.
struct TuneResponse {
  std::string role;           // "best", "median" or "worst" by the ranking objective
  std::size_t index = 0;      // in the tuning set
  double recorded = 0.0;      // tuned.json's per-scenario value of the ranking objective
  bool recorded_failed = false;
  SimulationResult tuned, baseline;           // every 20 ms recorded (scalar backend)
  double tuned_value = 0.0, baseline_value = 0.0;  // the ranking objective of each re-run
};

struct TuneRunReview {
  nlohmann::json tuned;                   // tuned.json, its required fields and gains checked
  LawKind law = LawKind::pdprl;
  ScenarioSet tuning_set;
  std::optional<ScenarioSet> heldout_set; // when the run names one other than the tuning set
  std::string ranking;                    // the first cost term (settling_time_x1 without terms)
  std::vector<TuneResponse> responses;    // best, median, worst
};

/// Reads dir/tuned.json and checks dir/history.csv and dir/comparison.csv by their layouts
/// (StudyError naming a missing field, a gain that breaks its rule, a corrupt CSV, an
/// unknown law or objective, a per-scenario list of another length than the set), resolves
/// the sets from run.study and re-simulates the three responses.
TuneRunReview review_tune_run(const LoadedRun& run, const std::filesystem::path& dir);

}  // namespace smctune
