// smctune tune STUDY [--resume] [--set name=value]... [--seed S] [--threads N] [--json]
//                    [--out DIR] [--quiet] [--backend scalar|batch] [--batch-width W] [--no-report]
// Tunes the study's [tune] law (src/tune/tune_study.hpp), prints the comparison of the
// tuned and the baseline gains on the tuning and held-out sets (or, with --json, the
// tuned.json document alone), and writes <out>/tuned.json, history.csv, comparison.csv
// and the checkpoint evaluations.log. Progress goes to stderr (bar on a terminal, a line
// every few seconds otherwise, nothing with --quiet).
// Exit code 3 when the study has [requirements] and no evaluated point met them all on
// the tuning set (the least-violating gains are written and printed).
// SIGINT: the evaluation in progress finishes and is logged, the partial result (best
// point so far) is written, exit code 130; `--resume` then continues to the answer an
// uninterrupted run gives, bit for bit. A second SIGINT restores the default action.
// Under mpirun with several ranks SIGTERM and SIGUSR1 count as SIGINT on rank 0 (the
// workers ignore them; docs/cluster.md): mpirun turns a Ctrl-C into SIGTERM to every
// rank but then exits 1 whatever the ranks return (Open MPI treats its own SIGINT as an
// abort and cannot forward it), while it forwards SIGUSR1 to every rank and exits with
// rank 0's code: `kill -USR1 <mpirun>` ends the run with exit code 130.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <tbb/global_control.h>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "evaluate/rank_distribution.hpp"
#include "report/atomic_file.hpp"
#include "report/evaluation_log.hpp"
#include "report/tune_report.hpp"
#include "study/study_problems.hpp"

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
  BackendChoice backend;
};

void run_tune(const TuneOptions& o) {
  const Study study = load_study_with_overrides(o.common);
  std::optional<tbb::global_control> threads;
  if (o.common.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.common.threads);

  // Every input is validated (the problem built) before the checkpoint is opened.
  const TuneProblem problem = tune_problem(study, backend_options(o.backend));
  const std::filesystem::path out_dir = output_directory(o.common, study);
  EvaluationLog log(out_dir / "evaluations.log", evaluation_log_fingerprint(run_fingerprint(o.common, study, o.backend)),
                    problem.space.dimension(),
                    logged_names(problem), o.resume);
  TuneStudyOptions options;
  options.checkpoint = &log;
  options.interrupt = &g_interrupted;
  options.progress = default_progress_mode(o.common.quiet);

  g_interrupted = false;
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  struct sigaction previous {};
  struct sigaction previous_term {};
  struct sigaction previous_usr1 {};
  const bool ranks = rank_count() > 1;
  sigaction(SIGINT, &action, &previous);
  if (ranks) {
    sigaction(SIGTERM, &action, &previous_term);
    sigaction(SIGUSR1, &action, &previous_usr1);
  }
  const auto restore = [&] {
    sigaction(SIGINT, &previous, nullptr);
    if (ranks) {
      sigaction(SIGTERM, &previous_term, nullptr);
      sigaction(SIGUSR1, &previous_usr1, nullptr);
    }
  };
  std::optional<TuneStudyResult> tuned;
  try {
    tuned = tune_study(problem, options);
  } catch (...) {
    restore();
    throw;
  }
  restore();
  const TuneStudyResult& result = *tuned;
  Provenance provenance = gather_provenance(o.common.threads, o.resume);
  provenance.backend = to_string(problem.tuning->backend());
  provenance.batch_width = problem.tuning->batch_width();
  provenance.search_seed = study.search_seed;
  provenance.scenario_seed = study.seed;
  // One result set, staged beside out_dir (which holds the checkpoint log), then moved
  // in entry by entry with tuned.json last, every move undone on a failure
  // (report/atomic_file.hpp): never a tuned.json without its history.csv.
  ResultFolder folder(out_dir);
  const nlohmann::json d = write_tune_result(folder.staging(), result, provenance);
  // [validate] run_after_tune: the worst cases of these gains, in the same set (and so in
  // its report).
  bool worst_case_violates = false;
  if (!result.summary.interrupted && study.validate.run_after_tune) {
    CommonOptions quiet = o.common;
    quiet.json = false;
    quiet.quiet = quiet.quiet || o.common.json;
    worst_case_violates =
        validate_into(study, folder.staging().string(), folder.staging() / "tuned.json", quiet, o.backend);
  }
  const bool validated = std::filesystem::exists(folder.staging() / "validate.json");
  if (!result.summary.interrupted)
    finish_run_folder("tune", o.common, study, folder.staging().string(), nlohmann::json::object(),
                      result.summary.wall_time, simulator_json(*problem.tuning));
  folder.commit({"tuned.json"});
  if (!validated) {  // a validation of earlier gains no longer applies
    std::filesystem::remove(out_dir / "validate.json");
    std::filesystem::remove(out_dir / "validate.md");
  }

  if (o.common.json) {
    std::cout << d.dump(2) << '\n';
  } else {
    std::printf("tune %s: law %s, %zu evaluations (%s), best cost %.6g, wall time %.1f s\n", study.name.c_str(),
                d["law"].get<std::string>().c_str(), result.summary.history.size(),
                result.summary.termination.text().c_str(), result.summary.best_cost, result.summary.wall_time);
    if (result.status != TuneStatus::unconstrained)
      std::printf("requirements on the tuning set: %s%s\n", std::string(to_string(result.status)).c_str(),
                  result.status == TuneStatus::infeasible
                      ? " (no evaluated point met them all: these are the least-violating gains)"
                      : " (every requirement holds)");
    std::printf("tuned gains:");
    for (const auto& [name, value] : d["searched"].items()) std::printf(" %s=%.6g", name.c_str(), value.get<double>());
    std::printf("\ncontinuity residual k + k1 + k2 - eps1 - eps2 = %.3g\n\n%s\nwrote %s/tuned.json, history.csv, "
                "comparison.csv, evaluations.log\n",
                d["residuals"]["continuity_k_k1_k2_minus_eps1_eps2"].get<double>(), tune_comparison_table(result).c_str(),
                out_dir.string().c_str());
  }
  std::fflush(stdout);
  if (result.summary.interrupted)
    throw Interrupted("partial result written to " + out_dir.string() + "; continue with --resume");
  if (result.status == TuneStatus::infeasible)
    throw Infeasible("no evaluated point meets every requirement on the tuning set; the least-violating gains and "
                     "their margins are in " + out_dir.string() + "/tuned.json (exit code 3)");
  if (worst_case_violates)
    throw Infeasible("a worst case of the tuned gains violates a per-scenario requirement (" + out_dir.string() +
                     "/validate.json; exit code 3)");
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand("tune", "tune the study's [tune] gains with NLopt over its scenario set");
  add_common_options(*cmd, options->common);
  add_report_option(*cmd, options->common);
  add_backend_option(*cmd, options->backend);
  cmd->add_flag("--resume", options->resume, "replay <out>/evaluations.log as a cache and continue the run");
  cmd->callback([options] { run_tune(*options); });
}

}  // namespace smctune::cli
