#pragma once
// The verbs of `smctune` (docs/cli.md). Each verb lives in its own
// <verb>_command.cpp: it declares its options on a CLI11 subcommand and calls the
// library. Exit codes: 0 success, 1 runtime failure, 2 refused input (bad study file
// or flag), 3 `tune` found no point meeting every [requirements] limit on the tuning set
// (results written, least-violating point; docs/requirements.md), 130 interrupted.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "evaluate/evaluator.hpp"
#include "study/study.hpp"

namespace smctune::cli {

/// Options every verb that reads a study shares.
struct CommonOptions {
  std::string study_path;
  std::vector<std::string> overrides;  // --set name=value, applied in order
  bool json = false;                   // one JSON document on stdout, nothing else
  std::string out_dir;                 // default results/<study name>
  int threads = 0;                     // 0: all cores
  std::uint64_t seed = 0;              // --seed: the search seed (seed_given false: the study's)
  bool seed_given = false;
  std::uint64_t scenario_seed = 0;     // --scenario-seed: the problem seed (given false: the study's)
  bool scenario_seed_given = false;
  bool quiet = false;
  bool no_report = false;              // --no-report (tune, pareto, fit, evaluate)
};

/// The check of every --out: a non-empty path (--out '' is refused, exit 2).
CLI::Validator non_empty_out_dir();

/// Adds study/--set/--json/--out/--threads/--seed/--scenario-seed/--quiet to a subcommand.
void add_common_options(CLI::App& command, CommonOptions& options, bool study_required = true);

/// Loads options.study_path, applies the overrides, --scenario-seed and --seed. Throws StudyError.
Study load_study_with_overrides(const CommonOptions& options);

/// What makes two tuning runs "the same run" for --resume: the study text, the
/// overrides, the seed and the program version (not --threads).
std::string run_fingerprint(const CommonOptions& options, const Study& study);

/// --backend scalar|batch and --batch-width W (docs/batch-backend.md) of a verb that
/// evaluates; the default "batch" at width 0 (the widest this CPU runs) falls back to
/// scalar where no SIMD width is available.
struct BackendChoice {
  std::string name = "batch";
  int width = 0;
};
void add_backend_option(CLI::App& command, BackendChoice& backend);
BackendOptions backend_options(const BackendChoice& backend);
/// The run fingerprint of a verb with --backend: `--resume` must not mix simulators.
std::string run_fingerprint(const CommonOptions& options, const Study& study, const BackendChoice& backend);

/// Output directory for a study: --out, else results/<study name>.
std::string output_directory(const CommonOptions& options, const Study& study);

/// Adds --no-report to a verb that writes a run report (report/run_report.hpp).
void add_report_option(CLI::App& command, CommonOptions& options);

/// The report of the run folder `dir` written into it: the folder read back and its
/// review computed (analysis/run_review.hpp), then formatted (report/run_report.hpp).
void write_folder_report(const std::filesystem::path& dir);

/// The end of a tune, pareto, fit or evaluate run: copies the study and writes run.json
/// into `out_dir` (report/run_record.hpp), then, unless --no-report, the report
/// (report.md, report.html, report/). `options`: the verb's own choices; `wall_time_s`
/// goes into the provenance, and so does `simulator` ({"backend", "batch_width"} as the
/// run's evaluator ran them; null for a verb without an evaluator: both keys left out).
void finish_run_folder(const std::string& verb, const CommonOptions& common, const Study& study,
                       const std::string& out_dir, const nlohmann::json& options, double wall_time_s,
                       const nlohmann::json& simulator = nullptr);

void add_report_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_evaluate_command(CLI::App& app);
void add_reach_command(CLI::App& app);
void add_fit_command(CLI::App& app);
void add_tune_command(CLI::App& app);
void add_reproduce_command(CLI::App& app);
void add_pareto_command(CLI::App& app);
void add_cost_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_sil_command(CLI::App& app);

/// `smctune validate` of a study whose tuned gains are in `tuned_file` (the study's own
/// when it does not exist): writes out/validate.json and validate.md, prints the table
/// (unless quiet or json; with json the document). True when a worst case of the tuned
/// gains violates a per-scenario requirement. Throws StudyError for bad input.
bool validate_into(const Study& study, const std::string& out, const std::filesystem::path& tuned_file,
                   const CommonOptions& common, const BackendChoice& backend);

/// Thrown by `tune` after writing a result that meets not every requirement: main exits 3.
struct Infeasible : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Thrown by a verb stopped by SIGINT after writing its partial result: main exits 130.
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace smctune::cli
