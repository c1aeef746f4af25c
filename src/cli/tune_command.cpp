// smctune tune STUDY [--resume] [--set name=value]... [--seed S] [--threads N] [--json]
//                    [--out DIR] [--quiet]
// Tunes the study's [tune] law (src/tune/tune_study.hpp), prints the comparison of the
// tuned and the baseline gains on the tuning and held-out sets (or, with --json, the
// tuned.json document alone), and writes <out>/tuned.json, history.csv, comparison.csv
// and the checkpoint evaluations.log. Progress goes to stderr (bar on a terminal, a line
// every few seconds otherwise, nothing with --quiet).
// SIGINT: the evaluation in progress finishes and is logged, the partial result (best
// point so far) is written, exit code 130; `--resume` then continues to the answer an
// uninterrupted run gives, bit for bit. A second SIGINT restores the default action.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <tbb/global_control.h>

#include "cli/commands.hpp"
#include "tune/tune_study.hpp"

namespace smctune::cli {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_sigint(int) {
  if (g_interrupted.exchange(true)) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}

struct TuneOptions {
  CommonOptions common;
  bool resume = false;
  std::string backend = "batch";
};

void run_tune(const TuneOptions& o) {
  const Study study = load_study_with_overrides(o.common);
  std::optional<tbb::global_control> threads;
  if (o.common.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.common.threads);

  TuneStudyOptions options;
  options.out_dir = output_directory(o.common, study);
  options.resume = o.resume;
  options.fingerprint_text = run_fingerprint(o.common, study);
  options.interrupt = &g_interrupted;
  options.progress = default_progress_mode(o.common.quiet);
  options.threads = o.common.threads;
  options.backend = backend_options(o.backend);
  options.fingerprint_text += "\nbackend " + o.backend;  // --resume must not mix simulators

  g_interrupted = false;
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  struct sigaction previous {};
  sigaction(SIGINT, &action, &previous);
  TuneStudyResult result;
  try {
    result = tune_study(study, options);
  } catch (...) {
    sigaction(SIGINT, &previous, nullptr);
    throw;
  }
  sigaction(SIGINT, &previous, nullptr);

  if (o.common.json) {
    std::cout << result.document.dump(2) << '\n';
  } else {
    const auto& d = result.document;
    std::printf("tune %s: law %s, %zu evaluations (%s), best cost %.6g, wall time %.1f s\n", study.name.c_str(),
                d["law"].get<std::string>().c_str(), result.summary.history.size(), result.summary.termination.c_str(),
                result.summary.best_cost, result.summary.wall_time);
    std::printf("tuned gains:");
    for (const auto& [name, value] : d["searched"].items()) std::printf(" %s=%.6g", name.c_str(), value.get<double>());
    std::printf("\ncontinuity residual k + k1 + k2 - eps1 - eps2 = %.3g\n\n%s\nwrote %s/tuned.json, history.csv, "
                "comparison.csv, evaluations.log\n",
                d["residuals"]["continuity_k_k1_k2_minus_eps1_eps2"].get<double>(), result.comparison_table.c_str(),
                options.out_dir.string().c_str());
  }
  std::fflush(stdout);
  if (result.summary.interrupted)
    throw Interrupted("partial result written to " + options.out_dir.string() + "; continue with --resume");
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand("tune", "tune the study's [tune] gains with NLopt over its scenario set");
  add_common_options(*cmd, options->common);
  add_backend_option(*cmd, options->backend);
  cmd->add_flag("--resume", options->resume, "replay <out>/evaluations.log as a cache and continue the run");
  cmd->callback([options] { run_tune(*options); });
}

}  // namespace smctune::cli
