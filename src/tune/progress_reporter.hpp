#pragma once
// Progress of a tuning run on stderr:
//   bar    (stderr is a terminal): one line redrawn in place at most 10 times a second,
//          "tune [#####.....] 312/1000 evals  best 0.4821  stage 1/2 GN_CRS2_LM  ETA 0:42"
//   lines  (otherwise): the same facts as a plain line every `line_period` seconds
//   none   (--quiet)
// Never on stdout, so `--json` output stays one document. The ETA extrapolates the
// evaluation rate of this process (replayed evaluations excluded) to the budget left.
#include <chrono>
#include <cstdio>
#include <string>

namespace smctune {

enum class ProgressMode { none, lines, bar };

/// bar if stderr is a terminal, else lines; none when quiet.
ProgressMode default_progress_mode(bool quiet);

class ProgressReporter {
 public:
  explicit ProgressReporter(ProgressMode mode, double line_period = 5.0, std::FILE* stream = stderr);

  /// After each evaluation: totals over the run, the budget, the best cost so far.
  void update(long evaluations, long budget, double best_cost, int stage, int stages, const std::string& algorithm,
              bool replayed);

  /// Ends the bar's line (and prints a last line in lines mode).
  void finish(const std::string& message);

 private:
  void draw(bool final);

  ProgressMode mode_;
  double line_period_;
  std::FILE* stream_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  bool drawn_ = false;
  long evaluations_ = 0, budget_ = 0, computed_ = 0, computed_at_start_ = -1;
  std::chrono::steady_clock::time_point first_computed_;
  double best_ = 0.0;
  int stage_ = 0, stages_ = 0;
  std::string algorithm_;
};

}  // namespace smctune
