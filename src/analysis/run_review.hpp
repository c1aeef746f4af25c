#pragma once
// A run folder read, checked and completed with what its report shows but the folder does
// not hold: the record and study (run_folder.hpp), and per verb the resolved scenario sets
// and re-simulated responses (tune_run_review.hpp, evaluate_run_review.hpp). The command
// line builds it (`smctune report DIR` and every verb at its end); report/run_report.hpp
// formats it and computes nothing.
#include <filesystem>
#include <optional>
#include <string>

#include "analysis/evaluate_run_review.hpp"
#include "analysis/run_folder.hpp"
#include "analysis/tune_run_review.hpp"

namespace smctune {

struct RunReview {
  LoadedRun run;
  std::string verb;                          // tune, evaluate, fit or pareto
  std::optional<TuneRunReview> tune;         // verb tune
  std::optional<EvaluateRunReview> evaluate; // verb evaluate
};

/// Loads DIR's record and study and computes the verb's review. StudyError naming the file
/// for a missing or corrupt input, an unknown verb, or a JSON field of the wrong type.
RunReview review_run_folder(const std::filesystem::path& dir);

}  // namespace smctune
