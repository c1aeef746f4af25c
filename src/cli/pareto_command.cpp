// smctune pareto STUDY [--resume] [--set ...] [--threads N] [--seed S] [--scenario-seed P] [--quiet]
//                      [--json] [--out DIR] [--backend scalar|batch] [--batch-width W] [--no-report]
//                      [--repeats R]
// The speed-versus-chattering fronts of every law of the study's [pareto] table by every
// method (src/tune/pareto_study.hpp): pareto.json, pareto.csv, the figures, and one
// evaluation log per run (<out>/<law>_<method>.log, the checkpoint `--resume` replays).
// SIGINT: the evaluation in progress finishes, the runs done so far are written, exit 130;
// `--resume` continues them. Under mpirun: `kill -USR1 <mpirun>` (cli/interrupt_guard.hpp).
// --repeats R: seeds S + 1 ... S + R - 1 into <out>/repeats/seed-<s>/, then repeats.json,
// repeats.csv and the report's "Repeats" section: each (law, method)'s and each law's
// hypervolume, mean and 95 % interval, and which methods' intervals separate.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <tbb/global_control.h>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "cli/interrupt_guard.hpp"
#include "cli/repeats.hpp"
#include "report/atomic_file.hpp"
#include "report/evaluation_log.hpp"
#include "report/pareto_report.hpp"
#include "study/study_problems.hpp"
#include "util/upper_case.hpp"

namespace smctune::cli {
namespace {

struct ParetoOptions {
  CommonOptions common;
  BackendChoice backend;
  bool resume = false;
  int repeats = 1;  // --repeats R: R search seeds on the same problem
};

void print_summary(const nlohmann::json& doc, const std::filesystem::path& out_dir) {
  std::printf("pareto %s: %s (speed) against %s (chattering), means over the tuning set; reference point (%g, %g)\n",
              doc["study"].get<std::string>().c_str(), doc["speed"].get<std::string>().c_str(),
              doc["chattering"].get<std::string>().c_str(), doc["reference"][0].get<double>(),
              doc["reference"][1].get<double>());
  std::printf("%-6s %-9s %6s %9s %6s %12s\n", "law", "method", "evals", "feasible", "front", "hypervolume");
  for (const auto& run : doc["runs"])
    std::printf("%-6s %-9s %6ld %9ld %6zu %12.5f\n", run["law"].get<std::string>().c_str(),
                run["method"].get<std::string>().c_str(), run["evaluations"].get<long>(),
                run["feasible_evaluations"].get<long>(), run["front_size"].get<std::size_t>(),
                run["hypervolume"].get<double>());
  std::printf("\n%-6s %6s %12s %22s %22s\n", "law", "front", "hypervolume", "knee (speed, chatt.)", "paper (speed, chatt.)");
  for (const auto& law : doc["laws"]) {
    char knee[64] = "-";
    if (law.contains("knee"))
      std::snprintf(knee, sizeof knee, "%.4g, %.4g", law["knee"]["speed"].get<double>(), law["knee"]["chattering"].get<double>());
    char paper[64];
    std::snprintf(paper, sizeof paper, "%.4g, %.4g%s", law["paper"]["speed"].get<double>(),
                  law["paper"]["chattering"].get<double>(), law["paper"]["feasible"].get<bool>() ? "" : " (infeasible)");
    std::printf("%-6s %6zu %12.5f %22s %22s\n", upper_case(law["law"].get<std::string>()).c_str(),
                law["front_size"].get<std::size_t>(), law["hypervolume"].get<double>(), knee, paper);
  }
  std::printf("\nshare of the row law's front dominated by the column law's front:\n%-6s", "");
  for (const auto& law : doc["laws"]) std::printf(" %6s", upper_case(law["law"].get<std::string>()).c_str());
  std::printf("\n");
  for (const auto& row : doc["laws"]) {
    const std::string r = row["law"].get<std::string>();
    std::printf("%-6s", upper_case(r).c_str());
    for (const auto& col : doc["laws"]) {
      const std::string c = col["law"].get<std::string>();
      if (c == r) std::printf(" %6s", "-");
      else std::printf(" %5.0f%%", 100.0 * doc["dominated_share"][r][c].get<double>());
    }
    std::printf("\n");
  }
  std::printf("\nverdict on \"%s\": %s\n  %s\n", doc["verdict"]["claim"].get<std::string>().c_str(),
              doc["verdict"]["outcome"].get<std::string>().c_str(), doc["verdict"]["text"].get<std::string>().c_str());
  std::printf("wrote %s/pareto.json, pareto.csv, pareto_paper.csv, hypervolume.csv, pareto.png/.svg, "
              "hypervolume.png/.svg and one evaluation log per run\n",
              out_dir.string().c_str());
}

enum class ParetoPrint { summary, line, none };

struct ParetoOutcome {
  nlohmann::json document;  // pareto.json
  std::filesystem::path out_dir;
  std::uint64_t scenario_seed = 0;  // the problem seed (the same for every repeat)
};

ParetoOutcome run_pareto_once(const ParetoOptions& o, ParetoPrint print) {
  const auto started = std::chrono::steady_clock::now();
  const Study study = load_study_with_overrides(o.common);
  std::optional<tbb::global_control> threads;
  if (o.common.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.common.threads);
  const ParetoProblem problem = pareto_problem(study, backend_options(o.backend));
  const std::filesystem::path out_dir = output_directory(o.common, study);
  const std::string fingerprint = run_fingerprint(o.common, study, o.backend);
  std::vector<std::unique_ptr<EvaluationLog>> logs;
  ParetoHooks hooks;
  hooks.checkpoint = [&](LawKind law, ParetoMethod method, std::size_t dimension,
                         const std::vector<std::string>& names) -> EvaluationCheckpoint* {
    const std::string run = std::string(to_string(law)) + "_" + std::string(to_string(method));
    std::filesystem::create_directories(out_dir);
    logs.push_back(std::make_unique<EvaluationLog>(out_dir / (run + ".log"),
                                                   evaluation_log_fingerprint(fingerprint + "\npareto run " + run),
                                                   dimension, names, o.resume));
    return logs.back().get();
  };
  const bool quiet = o.common.quiet || o.common.json;
  hooks.run_done = [&](const ParetoRun& run) {
    if (quiet) return;
    std::fprintf(stderr, "pareto: %s %s: %zu evaluations, %ld feasible, front %zu, hypervolume %.5f\n",
                 std::string(to_string(run.law)).c_str(), std::string(to_string(run.method)).c_str(), run.samples.size(),
                 run.feasible, run.front.size(), run.hypervolume);
  };
  std::optional<ParetoResult> result;
  {
    const InterruptGuard guard;
    result = pareto_study(problem, guard.flag(), hooks);
  }
  // One result set, staged beside out_dir (which holds the checkpoint logs), then moved
  // in entry by entry with pareto.json last, undone on a failure (report/atomic_file.hpp).
  ResultFolder folder(out_dir);
  const nlohmann::json doc = write_pareto_result(folder.staging(), *result);
  if (!result->interrupted)
    finish_run_folder("pareto", o.common, study, folder.staging().string(), nlohmann::json::object(),
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
                      nlohmann::json{{"backend", std::string(to_string(result->backend))}, {"batch_width", result->batch_width}});
  folder.commit({"pareto.json"});
  if (print == ParetoPrint::summary && o.common.json) std::cout << doc.dump(2) << '\n';
  else if (print == ParetoPrint::summary) print_summary(doc, out_dir);
  else if (print == ParetoPrint::line)
    std::printf("repeat with search seed %llu: %zu runs (%s)\n", static_cast<unsigned long long>(study.search_seed),
                doc["runs"].size(), out_dir.string().c_str());
  std::fflush(stdout);
  if (result->interrupted) throw Interrupted("partial fronts written to " + out_dir.string() + "; continue with --resume");
  return {doc, out_dir, study.seed};
}

// Hypervolume of every (law, method) run and of every law's front (group "laws", the
// law as method: the laws are ranked against each other as the methods of one law are).
void add_repeat(RepeatSummary& summary, const nlohmann::json& doc, std::uint64_t seed, const std::string& folder) {
  const auto add = [&](const std::string& law, const std::string& method, double hypervolume) {
    for (RepeatSeries& s : summary.series)
      if (s.group == law && s.method == method) {
        s.runs.push_back({seed, folder, "complete", hypervolume});
        return;
      }
    summary.series.push_back({law, method, {{seed, folder, "complete", hypervolume}}, {}});
  };
  for (const auto& run : doc["runs"])
    add(run["law"].get<std::string>(), run["method"].get<std::string>(), run["hypervolume"].get<double>());
  for (const auto& law : doc["laws"]) add("laws", law["law"].get<std::string>(), law["hypervolume"].get<double>());
}

void run_pareto(const ParetoOptions& o) {
  if (o.repeats <= 1) {
    (void)run_pareto_once(o, ParetoPrint::summary);
    return;
  }
  // --repeats R: this folder's run (the study's search seed S), then S + 1 ... S + R - 1
  // under repeats/seed-<s>/, the problem unchanged.
  const ParetoOutcome first = run_pareto_once(o, o.common.json ? ParetoPrint::none : ParetoPrint::summary);
  const std::uint64_t seed = first.document["seed"].get<std::uint64_t>();
  RepeatSummary summary;
  summary.verb = "pareto";
  summary.measure = "hypervolume";
  summary.higher_is_better = true;
  summary.scenario_seed = first.scenario_seed;
  add_repeat(summary, first.document, seed, ".");
  for (int r = 1; r < o.repeats; ++r) {
    ParetoOptions repeat = o;
    repeat.common = repeat_options(o.common, first.out_dir, seed, r);
    const ParetoOutcome next = run_pareto_once(repeat, o.common.json ? ParetoPrint::none : ParetoPrint::line);
    add_repeat(summary, next.document, repeat.common.seed, repeat_folder(repeat.common.seed));
  }
  finish_repeats(summary, o.common, first.out_dir, first.document);
}

}  // namespace

void add_pareto_command(CLI::App& app) {
  auto options = std::make_shared<ParetoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "pareto", "speed-versus-chattering fronts of each law of [pareto] (NSGA-II, MOEA/D, epsilon constraint, weighted sum)");
  add_common_options(*cmd, options->common);
  add_report_option(*cmd, options->common);
  add_backend_option(*cmd, options->backend);
  cmd->add_flag("--resume", options->resume, "replay <out>/<law>_<method>.log as a cache and continue the runs");
  add_repeats_option(*cmd, options->repeats);
  cmd->callback([options] { run_pareto(*options); });
}

}  // namespace smctune::cli
