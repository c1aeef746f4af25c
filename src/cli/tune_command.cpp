// smctune tune STUDY [--resume] [--set name=value]... [--seed S] [--scenario-seed P] [--threads N]
//                    [--json] [--out DIR] [--quiet] [--backend scalar|batch] [--batch-width W]
//                    [--no-report] [--repeats R]
// Tunes the study's [tune] law (src/tune/tune_study.hpp), prints the comparison of the
// tuned and the baseline gains on the tuning and held-out sets (or, with --json, the
// tuned.json document alone), and writes <out>/tuned.json, history.csv, comparison.csv
// and the checkpoint evaluations.log. Progress goes to stderr (bar on a terminal, a line
// every few seconds otherwise, nothing with --quiet).
// --repeats R: the same problem searched again with search seeds S + 1 ... S + R - 1 into
// <out>/repeats/seed-<s>/ (complete run folders without reports), then repeats.json,
// repeats.csv and the report's "Repeats" section: the mean and 95 % interval of the best
// cost (report/repeats_report.hpp). The exit code is the first run's.
// Exit code 3 when the study has [requirements] and no evaluated point met them all on
// the tuning set (the least-violating gains are written and printed).
// SIGINT: the evaluation in progress finishes and is logged, the partial result (best
// point so far) is written, exit code 130; `--resume` then continues to the answer an
// uninterrupted run gives, bit for bit. Under mpirun: `kill -USR1 <mpirun>`
// (cli/interrupt_guard.hpp).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <tbb/global_control.h>

#include "cli/commands.hpp"
#include "cli/interrupt_guard.hpp"
#include "cli/provenance.hpp"
#include "cli/repeats.hpp"
#include "evaluate/rank_distribution.hpp"
#include "report/atomic_file.hpp"
#include "report/evaluation_log.hpp"
#include "report/tune_report.hpp"
#include "study/study_problems.hpp"

namespace smctune::cli {
namespace {

struct TuneOptions {
  CommonOptions common;
  bool resume = false;
  BackendChoice backend;
  int repeats = 1;             // --repeats R: R search seeds on the same problem
};

// What one tune left behind, for the caller to print and to turn into an exit code.
struct TuneOutcome {
  nlohmann::json document;           // tuned.json
  std::filesystem::path out_dir;
  std::uint64_t scenario_seed = 0;   // the problem seed (the same for every repeat)
  bool infeasible = false;
  bool worst_case_violates = false;
};

enum class TunePrint { table, line, none };

void print_tune_result(TunePrint print, bool json, const Study& study, const TuneStudyResult& result,
                       const nlohmann::json& d, const std::filesystem::path& out_dir) {
  if (print == TunePrint::table && json) {
    std::cout << d.dump(2) << '\n';
  } else if (print == TunePrint::table) {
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
  } else if (print == TunePrint::line) {
    std::printf("repeat with search seed %llu: %s, best cost %.6g after %zu evaluations (%s)\n",
                static_cast<unsigned long long>(study.search_seed), std::string(to_string(result.status)).c_str(),
                result.summary.best_cost, result.summary.history.size(), out_dir.string().c_str());
  }
  std::fflush(stdout);
}

TuneOutcome run_tune_once(const TuneOptions& o, TunePrint print, bool validate_after) {
  const Study study = load_study_with_overrides(o.common);
  std::optional<tbb::global_control> threads;
  if (o.common.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.common.threads);

  // Every input is validated (the problem built) before the checkpoint is opened.
  const TuneProblem problem = tune_problem(study, backend_options(o.backend));
  const std::filesystem::path out_dir = output_directory(o.common, study);
  std::filesystem::create_directories(out_dir);
  EvaluationLog log(out_dir / "evaluations.log", evaluation_log_fingerprint(run_fingerprint(o.common, study, o.backend)),
                    problem.space.dimension(),
                    logged_names(problem), o.resume);
  TuneStudyOptions options;
  options.checkpoint = &log;
  options.progress = default_progress_mode(o.common.quiet);

  std::optional<TuneStudyResult> tuned;
  {
    const InterruptGuard guard;
    options.interrupt = guard.flag();
    tuned = tune_study(problem, options);
  }
  const TuneStudyResult& result = *tuned;
  Provenance provenance = gather_provenance(o.common.threads, o.resume, study);
  provenance.backend = to_string(problem.tuning->backend());
  provenance.batch_width = problem.tuning->batch_width();
  // One result set, staged beside out_dir (which holds the checkpoint log), then moved
  // in entry by entry with tuned.json last, every move undone on a failure
  // (report/atomic_file.hpp): never a tuned.json without its history.csv.
  ResultFolder folder(out_dir);
  TuneOutcome outcome;
  outcome.out_dir = out_dir;
  outcome.scenario_seed = study.seed;
  outcome.document = write_tune_result(folder.staging(), result, tune_provenance_json(provenance, result.summary));
  const nlohmann::json& d = outcome.document;
  // [validate] run_after_tune: the worst cases of these gains, in the same set (and so in
  // its report).
  if (!result.summary.interrupted && validate_after && study.validate.run_after_tune) {
    CommonOptions quiet = o.common;
    quiet.json = false;
    quiet.quiet = quiet.quiet || o.common.json;
    outcome.worst_case_violates =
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

  print_tune_result(print, o.common.json, study, result, d, out_dir);
  if (result.summary.interrupted)
    throw Interrupted("partial result written to " + out_dir.string() + "; continue with --resume");
  outcome.infeasible = result.status == TuneStatus::infeasible;
  return outcome;
}

// The exit code of a tune: 3 when the first (or only) run is infeasible or a worst case
// violates a requirement.
void finish_tune(const TuneOutcome& outcome) {
  if (outcome.infeasible)
    throw Infeasible("no evaluated point meets every requirement on the tuning set; the least-violating gains and "
                     "their margins are in " + outcome.out_dir.string() + "/tuned.json (exit code 3)");
  if (outcome.worst_case_violates)
    throw Infeasible("a worst case of the tuned gains violates a per-scenario requirement (" + outcome.out_dir.string() +
                     "/validate.json; exit code 3)");
}

RepeatRun repeat_run(const TuneOutcome& outcome, const std::string& folder) {
  return {outcome.document["seed"].get<std::uint64_t>(), folder, outcome.document["status"].get<std::string>(),
          outcome.document["cost"].get<double>()};
}

void run_tune(const TuneOptions& o) {
  if (o.repeats <= 1) {
    finish_tune(run_tune_once(o, TunePrint::table, true));
    return;
  }
  // --repeats R: this folder's run (the study's search seed S, as without --repeats), then
  // seeds S + 1 ... S + R - 1 under repeats/seed-<s>/ on the same problem.
  const TuneOutcome first = run_tune_once(o, o.common.json ? TunePrint::none : TunePrint::table, true);
  const std::uint64_t seed = first.document["seed"].get<std::uint64_t>();
  RepeatSummary summary;
  summary.verb = "tune";
  summary.measure = "best cost";
  summary.higher_is_better = false;
  summary.scenario_seed = first.scenario_seed;
  RepeatSeries series;
  series.group = first.document["law"].get<std::string>();
  series.method = "stages";
  series.runs.push_back(repeat_run(first, "."));
  for (int r = 1; r < o.repeats; ++r) {
    TuneOptions repeat = o;
    repeat.common = repeat_options(o.common, first.out_dir, seed, r);
    series.runs.push_back(repeat_run(run_tune_once(repeat, o.common.json ? TunePrint::none : TunePrint::line, false),
                                     repeat_folder(repeat.common.seed)));
  }
  summary.series.push_back(series);
  finish_repeats(summary, o.common, first.out_dir, first.document);
  finish_tune(first);
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand("tune", "tune the study's [tune] gains with NLopt over its scenario set");
  add_common_options(*cmd, options->common);
  add_report_option(*cmd, options->common);
  add_backend_option(*cmd, options->backend);
  cmd->add_flag("--resume", options->resume, "replay <out>/evaluations.log as a cache and continue the run");
  add_repeats_option(*cmd, options->repeats);
  cmd->callback([options] { run_tune(*options); });
}

}  // namespace smctune::cli
