// smctune pareto STUDY [--set ...] [--threads N] [--seed S] [--quiet] [--json] [--out DIR]
//                      [--backend scalar|batch] [--batch-width W] [--no-report]
// The speed-versus-chattering front: one tune per weight of the study's [pareto] table
// (src/tune/pareto_sweep.hpp) into <out>/w_<i>/, the front in pareto.json, pareto.csv
// and pareto.png/.svg.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <tbb/global_control.h>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "report/evaluation_log.hpp"
#include "report/pareto_report.hpp"
#include "report/tune_report.hpp"
#include "study/study_problems.hpp"

namespace smctune::cli {
namespace {

struct ParetoOptions {
  CommonOptions common;
  BackendChoice backend;
};

void run_pareto(const ParetoOptions& po) {
  const CommonOptions& o = po.common;
  const auto started = std::chrono::steady_clock::now();
  const Study study = load_study_with_overrides(o);
  std::optional<tbb::global_control> threads;
  if (o.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.threads);
  const ParetoProblem problem = pareto_problem(study, backend_options(po.backend));
  const std::filesystem::path out_dir = output_directory(o, study);
  const std::string fingerprint = run_fingerprint(o, study, po.backend);
  TuneStudyOptions options;
  options.progress = default_progress_mode(o.quiet);
  // Each weight's run: its own checkpoint and tune result in <out>/w_<i>/.
  std::unique_ptr<EvaluationLog> log;
  ParetoHooks hooks;
  hooks.checkpoint = [&](std::size_t, double w, const std::string& dir) -> EvaluationCheckpoint* {
    const std::size_t dimension = problem.tune.free.size();
    log = std::make_unique<EvaluationLog>(out_dir / dir / "evaluations.log",
                                          evaluation_log_fingerprint(fingerprint + "\npareto weight " + std::to_string(w)), dimension,
                                          logged_objective_names(), false);
    return log.get();
  };
  hooks.point_done = [&](std::size_t, const std::string& dir, const TuneStudyResult& result) {
    Provenance provenance = gather_provenance(o.threads, false);
    provenance.backend = to_string(result.tuning.evaluator->backend());
    provenance.batch_width = result.tuning.evaluator->batch_width();
    write_tune_result(out_dir / dir, result, provenance);
  };
  const ParetoResult result = pareto_sweep(problem, options, hooks);
  const nlohmann::json doc = write_pareto_result(out_dir, result);
  finish_run_folder("pareto", o, study, out_dir.string(), nlohmann::json::object(),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  if (o.json) {
    std::cout << doc.dump(2) << '\n';
    return;
  }
  std::printf("pareto %s: %s (speed) against %s (chattering), means over the tuning set\n", study.name.c_str(),
              doc["speed"].get<std::string>().c_str(), doc["chattering"].get<std::string>().c_str());
  std::printf("%8s %14s %14s %s\n", "weight", "speed", "chattering", "front");
  std::printf("%8s %14.6g %14.6g %s\n", "paper", doc["baseline"]["speed"].get<double>(),
              doc["baseline"]["chattering"].get<double>(), "(reference)");
  for (const auto& p : doc["points"])
    std::printf("%8.3g %14.6g %14.6g %s\n", p["weight"].get<double>(), p["speed"].get<double>(),
                p["chattering"].get<double>(), p["non_dominated"].get<bool>() ? "yes" : "dominated");
  std::printf("wrote %s/pareto.json, pareto.csv, pareto.png/.svg and one tune result per weight\n",
              out_dir.string().c_str());
}

}  // namespace

void add_pareto_command(CLI::App& app) {
  auto options = std::make_shared<ParetoOptions>();
  CLI::App* cmd = app.add_subcommand("pareto", "speed-versus-chattering front: one tune per weight of [pareto]");
  add_common_options(*cmd, options->common);
  add_report_option(*cmd, options->common);
  add_backend_option(*cmd, options->backend);
  cmd->callback([options] { run_pareto(*options); });
}

}  // namespace smctune::cli
