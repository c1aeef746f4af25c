#pragma once
// `smctune tune STUDY` as a library call (STYLE 14): tunes the study's [tune] law over
// its scenario set with the study's weighted cost (src/evaluate/), then evaluates the
// tuned and the baseline gains (the study's [controller], i.e. the paper's) on the
// tuning set and on the held-out set, and writes into out_dir, atomically:
//
//   evaluations.log   the append-only checkpoint (tune/evaluation_log.hpp)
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
// Order of work: every input is validated (StudyError) before the log is opened, so a
// refused run writes nothing. An interrupt still writes the three result files, from
// the best point so far, with termination "interrupted".
#include <atomic>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "study/study.hpp"
#include "tune/progress_reporter.hpp"
#include "evaluate/evaluator.hpp"
#include "tune/tuner.hpp"

namespace smctune {

struct TuneStudyOptions {
  std::filesystem::path out_dir;
  bool resume = false;
  std::string fingerprint_text;                 // what makes two runs the same run
  const std::atomic<bool>* interrupt = nullptr;
  ProgressMode progress = ProgressMode::none;
  int threads = 0;                              // provenance only (0: all cores)
  BackendOptions backend;                       // simulator of every evaluation
};

struct TuneStudyResult {
  TuneSummary summary;
  nlohmann::json document;       // tuned.json
  std::string comparison_table;  // human-readable, for stdout
};

TuneStudyResult tune_study(const Study& study, const TuneStudyOptions& options);

}  // namespace smctune
