// smctune evaluate STUDY [--scenarios NAME] [--law L]... [--set name=value]... [--threads N]
//                        [--backend scalar|batch] [--batch-width W] [--json] [--out DIR] [--no-report]
// Evaluates every controller variant of the study (its laws with its gains) over a
// scenario set (default: [scenarios].default) and prints every objective aggregated
// over the set (mean / max), the cost terms, failures and the weighted cost J. Writes
// <out>/scenarios.csv, <out>/metrics.csv (per-scenario objectives) and
// <out>/evaluate.json; all three are byte-identical at any --threads, but for
// evaluate.json's "provenance" object (study files and hashes, overrides, seed, --threads,
// versions, git commit).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include <tbb/global_control.h>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "report/evaluation_report.hpp"
#include "evaluate/evaluator.hpp"
#include "report/atomic_file.hpp"

namespace smctune::cli {
namespace {

struct EvaluateOptions {
  CommonOptions common;
  std::string scenario_set;
  std::vector<std::string> laws;
  BackendChoice backend;
};

void run_evaluate(const EvaluateOptions& o) {
  Study study = load_study_with_overrides(o.common);
  if (!o.laws.empty()) {
    study.laws.clear();
    for (const auto& l : o.laws) study.laws.push_back(*parse_law_kind(l));
    validate_study(study);
  }
  std::optional<tbb::global_control> threads;
  if (o.common.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.common.threads);

  const auto t0 = std::chrono::steady_clock::now();
  EvaluationInputs inputs = evaluation_inputs(study, o.scenario_set);
  inputs.backend = backend_options(o.backend);
  const Evaluator evaluator(inputs);  // refuses bad input before anything runs
  std::vector<Evaluation> evaluations;
  for (LawKind law : study.laws) evaluations.push_back(evaluator.evaluate_baseline(law));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json runs = nlohmann::json::array();
  for (const Evaluation& e : evaluations) runs.push_back(evaluation_to_json(e, evaluator.cost(), evaluator.scenario_set()));
  nlohmann::json document = {{"study", study.name},
                             {"seed", study.seed},
                             {"scenario_set", evaluator.scenario_set().name},
                             {"scenarios", evaluator.scenario_set().scenarios.size()},
                             {"evaluations", runs}};
  document["provenance"] = run_provenance(o.common, study, simulator_json(evaluator));
  const std::string out = output_directory(o.common, study);
  const auto t_outputs = std::chrono::steady_clock::now();
  // One result set: staged beside `out`, then put in place whole (report/atomic_file.hpp).
  ResultFolder folder(out);
  const std::string staging = folder.staging().string();
  write_evaluation_files(staging, evaluator.scenario_set(), evaluations);
  write_file_atomic(staging + "/evaluate.json", document.dump(2) + "\n");
  finish_run_folder("evaluate", o.common, study, staging,
                    {{"scenario_set", o.scenario_set}, {"laws", o.laws}}, seconds, simulator_json(evaluator));
  folder.commit({"evaluate.json"});
  // Writing the files and the report (its gnuplot figure) takes the same time with either
  // backend; printed apart from the simulations so that a comparison of backends can
  // read the part the backend changes.
  const double writing_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_outputs).count();

  if (o.common.json) {
    std::cout << document.dump(2) << '\n';
    return;
  }
  const ScenarioSet& set = evaluator.scenario_set();
  std::string factors;
  for (const auto& f : set.factors) factors += (factors.empty() ? "" : ", ") + f;
  std::printf("study %s: scenario set '%s', %zu scenarios (varying %s), horizon %g s, observer %s, zdot %s\n\n",
              study.name.c_str(), set.name.c_str(), set.scenarios.size(), factors.empty() ? "nothing" : factors.c_str(),
              study.simulation.horizon, std::string(to_string(study.controller.observer)).c_str(),
              std::string(to_string(study.controller.zdot)).c_str());
  std::fputs(evaluation_table(evaluations, evaluator.cost()).c_str(), stdout);
  const double sims = static_cast<double>(set.scenarios.size() * evaluations.size());
  std::printf("\n%.0f simulations in %.3f s (%.1f per second, %s backend", sims, seconds, sims / seconds,
              std::string(to_string(evaluator.backend())).c_str());
  if (evaluator.batch_width() > 0) std::printf(", %d lanes", evaluator.batch_width());
  std::printf(")\nwrote %s/scenarios.csv, metrics.csv, evaluate.json%s in %.3f s\n", out.c_str(),
              o.common.no_report ? "" : ", report.md, report.html (figure by gnuplot)", writing_seconds);
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = app.add_subcommand("evaluate", "evaluate the study's controllers over a scenario set");
  add_common_options(*cmd, options->common);
  add_report_option(*cmd, options->common);
  cmd->add_option("--scenarios", options->scenario_set, "scenario set of [scenarios.sets] (default: [scenarios].default)");
  cmd->add_option("--law", options->laws, "restrict to these laws")->check(CLI::IsMember(law_kind_names()));
  add_backend_option(*cmd, options->backend);
  cmd->callback([options] { run_evaluate(*options); });
}

}  // namespace smctune::cli
