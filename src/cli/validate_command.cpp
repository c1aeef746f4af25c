// smctune validate DIR|STUDY [--set name=value]... [--samples N] [--max-evaluations N]
//                  [--threads N] [--backend scalar|batch] [--json] [--out DIR]
// After tuning, searches for the worst case of every requirement over the study's
// [validate] box (docs/validate.md; tune/validation_study.hpp), for the tuned gains and
// the baseline (the study's own). DIR: a tune run folder (its study copy, overrides and
// seed from run.json, the tuned gains from tuned.json); STUDY: a study file, whose tuned
// gains are read from its output folder's tuned.json when there is one (else the study's
// gains are validated against themselves). Writes <out>/validate.json and
// <out>/validate.md atomically (out: DIR, --out, or results/<study>), prints a table;
// --json prints validate.json's document only. Exit 3 when a worst case of the tuned gains
// violates a requirement that bounds every scenario (a `max` aggregate).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <tbb/global_control.h>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "cli/tuned_controller.hpp"
#include "report/atomic_file.hpp"
#include "analysis/run_folder.hpp"
#include "report/validation_report.hpp"
#include "util/study_error.hpp"
#include "study/study_problems.hpp"

namespace smctune::cli {
namespace {

namespace fs = std::filesystem;

struct ValidateOptions {
  CommonOptions common;
  BackendChoice backend;
  int samples = -1;
  int max_evaluations = -1;
};

void run_validate(const ValidateOptions& o) {
  const bool is_run_folder = fs::is_directory(o.common.study_path);
  Study study;
  std::string out;
  if (is_run_folder) {
    study = load_run_record(o.common.study_path).study;
    apply_overrides(study, o.common.overrides);
    out = o.common.out_dir.empty() ? o.common.study_path : o.common.out_dir;
  } else {
    study = load_study_with_overrides(o.common);
    out = output_directory(o.common, study);
  }
  if (o.common.seed_given) study.validate.seed = o.common.seed;
  if (o.samples >= 0) study.validate.samples = o.samples;
  if (o.max_evaluations >= 0) study.validate.max_evaluations = o.max_evaluations;
  if (auto broken = study.validate.Validate())
    throw StudyError("--samples/--max-evaluations: key 'validate." + broken->key + "': rule " + broken->rule + ", got " +
                     broken->value);
  std::optional<tbb::global_control> threads;
  if (o.common.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.common.threads);
  const fs::path tuned_file = fs::path(is_run_folder ? o.common.study_path : out) / "tuned.json";
  // validate.json and validate.md as one set (report/atomic_file.hpp), validate.json last.
  ResultFolder folder(out);
  const bool violates = validate_into(study, folder.staging().string(), tuned_file, o.common, o.backend);
  folder.commit({"validate.json"});
  if (!o.common.json && !o.common.quiet) std::printf("wrote %s/validate.json, validate.md\n", out.c_str());
  if (violates) throw Infeasible("a worst case of the tuned gains violates a per-scenario requirement");
}

}  // namespace

bool validate_into(const Study& study, const std::string& out, const std::filesystem::path& tuned_file,
                   const CommonOptions& common, const BackendChoice& backend) {
  const auto t0 = std::chrono::steady_clock::now();
  const TuneProblem tune = tune_problem(study, backend_options(backend));
  ValidationProblem problem;
  problem.study = study.name;
  problem.law = tune.settings.law;
  problem.settings = study.validate;
  problem.base = study.closed_loop(problem.law);
  problem.base.model = study.plant;
  problem.base.options.metrics = study.objective.metrics;
  problem.baseline = tune.space.controller(tune.space.decision(tune.space.baseline()));
  problem.tuned = fs::exists(tuned_file) ? tuned_gains(study, tuned_file) : problem.baseline;
  problem.tuned.law = problem.baseline.law = problem.law;
  problem.limits = tuning_limits(tune);
  if (problem.limits.empty())
    throw StudyError(study.origin() + ": key 'requirements': rule `smctune validate` checks the [requirements], got none");

  const ValidationResult result = validate_gains(problem);
  nlohmann::json document = validation_json(result);
  document["tuned_gains_from"] = fs::exists(tuned_file) ? tuned_file.string() : std::string("the study (no tuned.json)");
  document["provenance"] =
      run_provenance(common, study, {{"wall_time_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}});
  write_file_atomic(out + "/validate.json", document.dump(2) + "\n");
  write_file_atomic(out + "/validate.md", "# " + study.name + ": worst cases\n\n" + validation_markdown(document));
  if (common.json) std::cout << document.dump(2) << '\n';
  else if (!common.quiet) {
    std::fputs(validation_summary_text(result).c_str(), stdout);
    std::printf("validated in %.1f s\n", document["provenance"]["wall_time_s"].get<double>());
  }
  return result.tuned_violates;
}

void add_validate_command(CLI::App& app) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "search the worst case of every requirement for the tuned and the baseline gains");
  add_common_options(*cmd, options->common);
  cmd->get_option("study")->description("a tune run folder (results/<study>) or a study file");
  cmd->add_option("--samples", options->samples, "Monte Carlo points (default [validate].samples)")->check(CLI::PositiveNumber);
  cmd->add_option("--max-evaluations", options->max_evaluations,
                  "search budget per requirement and gain set (default [validate].max_evaluations)")
      ->check(CLI::NonNegativeNumber);
  add_backend_option(*cmd, options->backend);
  cmd->callback([options] { run_validate(*options); });
}

}  // namespace smctune::cli
