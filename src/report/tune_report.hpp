#pragma once
// The outputs of `smctune tune` (tune/tune_study.hpp), written atomically into a
// directory:
//
//   tuned.json        gains, residuals, settings, stages, evaluations, termination,
//                     aggregated and per-scenario objectives, the comparison, and a
//                     separate "provenance" object (wall time, git commit, versions,
//                     threads, replayed evaluations): everything outside "provenance"
//                     is byte-identical for the same study and seed at any thread
//                     count, and after --resume
//   history.csv       one row per evaluation: index, stage, algorithm, cost, best so
//                     far, the searched values, the logged objectives
//   comparison.csv    set, metric, baseline, tuned, relative improvement
//                     (baseline - tuned) / baseline (> 0: the tuned gains are better)
//
// The checkpoint evaluations.log beside them is report/evaluation_log.hpp.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tune/tune_study.hpp"

namespace smctune {

/// Every tunable controller parameter by name (sim/controller_parameters.hpp order).
nlohmann::json controller_gains_json(const ControllerSpec& controller);

/// tuned.json's document; `provenance` (cli/provenance.hpp) goes in as its "provenance".
nlohmann::json tune_result_json(const TuneStudyResult& result, const nlohmann::json& provenance);
std::string tune_history_csv(const TuneStudyResult& result);
std::string tune_comparison_csv(const TuneStudyResult& result);
/// robustness.csv: axis, value, gains (tuned | baseline), the four metrics' means, failures.
std::string robustness_csv(const RobustnessCurves& curves);
/// The comparison as the text table `smctune tune` prints.
std::string tune_comparison_table(const TuneStudyResult& result);

/// Writes tuned.json, history.csv, comparison.csv (and robustness.csv on a rig) into
/// `directory`; returns tuned.json's document.
nlohmann::json write_tune_result(const std::filesystem::path& directory, const TuneStudyResult& result,
                                 const nlohmann::json& provenance);

}  // namespace smctune
