// smctune cost STUDY [--set name=value]... [--seed S] [--threads N] [--backend scalar|batch]
//                    [--batch-width W]
// The study's tuning problem as a black box for an external optimiser (Optuna, pyswarms,
// a script of one's own), evaluated exactly as `smctune tune` evaluates it
// (src/tune/tune_study.hpp: the [tune] law over the [tune].scenario_set, the weighted
// cost, the [requirements] limits resolved against the study's gains).
//
// stdout, line 1: one JSON object describing the problem:
//   {"dimension": n, "coordinates": [{"name", "lower", "upper", "log"}...],
//    "baseline": [n numbers: the study's gains in the unit box], "law", "scenario_set",
//    "scenarios", "constraints": [names]}
// then, for every line of stdin holding n numbers y_1..y_n in [0, 1] (the decision in the
// unit box of [tune]'s search space, continuity eliminated as in `tune`), one JSON line:
//   {"cost": J, "violation": v, "feasible": v == 0, "phi": phi, "constraints": [g_i]}
// with v = sum max(0, g_i) and phi the feasibility-first scalar of the NLopt stages
// without constraint support (J / (1 + J) when feasible, 1 + v otherwise;
// src/tune/feasibility_ranking.hpp), which one minimises for the same ranking as `tune`.
// Empty lines and lines starting with '#' are skipped. stdout is flushed after every
// line, so a driver can hold the process open and ask point by point.
//
// Refused (exit 2, nothing more printed): a line with another count of numbers, a token
// that is not a number, a number outside [0, 1] or not finite, a line longer than 1 MiB:
// "stdin:<line>: ...", the token echoed to at most 64 characters; a number that
// underflows (1e-400) is 0 or a subnormal and accepted (report/cost_input.hpp).
// A study whose [tune] keeps the continuity constraint as an equality (constraint =
// "equality") is refused: the black box has no equality constraint to hand back.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "cli/commands.hpp"
#include "report/cost_input.hpp"
#include "report/cost_output.hpp"
#include "study/study_problems.hpp"
#include "tune/cost_point.hpp"
#include "tune/tune_study.hpp"

namespace smctune::cli {
namespace {

struct CostOptions {
  CommonOptions common;
  BackendChoice backend;
};

void run_cost(const CostOptions& o) {
  const Study study = load_study_with_overrides(o.common);
  std::optional<tbb::global_control> threads;
  if (o.common.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.common.threads);
  const TuneProblem problem = tune_problem(study, backend_options(o.backend));
  check_black_box_problem(problem, "`smctune cost`");
  const std::vector<ResolvedLimit> limits = tuning_limits(problem);
  const TuningCost cost = tuning_cost(problem, limits);
  std::cout << cost_problem_json(problem, cost).dump() << std::endl;
  long line = 0;
  std::string buffer;
  // Bounded lines, strict numbers (report/cost_input.hpp).
  while (const std::optional<std::string> read = read_cost_line(std::cin, line + 1, buffer)) {
    const std::string& text = *read;
    ++line;
    const std::size_t first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos || text[first] == '#') continue;
    const std::vector<double> y = parse_unit_box_line(text, line, problem.space.dimension());
    const nlohmann::json out = cost_point_json(evaluate_cost_point(problem, limits, cost, y));
    std::cout << out.dump() << std::endl;
  }
}

}  // namespace

void add_cost_command(CLI::App& app) {
  auto options = std::make_shared<CostOptions>();
  CLI::App* cmd = app.add_subcommand(
      "cost", "the study's tuning cost as a black box: unit-box decisions on stdin, one JSON line per point on stdout");
  add_common_options(*cmd, options->common);
  add_backend_option(*cmd, options->backend);
  cmd->callback([options] { run_cost(*options); });
}

}  // namespace smctune::cli
