#pragma once
// The four front-finding methods of `smctune pareto` on one law (docs/pareto.md), each
// spending at most `budget` evaluations of the tuning set, every one kept in the run's
// archive (ParetoRunLog, in evaluation order):
//
//   nsga2     pagmo's NSGA-II, population P (the paper's gains, then P - 1 points drawn
//             from the seed within +-0.15 of the paper's gains in the unit box, where
//             the requirements, whose limits those gains set, can be met), generations
//             until the budget is spent; SBX crossover 0.95 (eta_c 15), polynomial
//             mutation 1/n (eta_m 20).
//   moead     pagmo's MOEA/D-DE, the same population, grid weights, Tchebycheff
//             decomposition, 20 neighbours (at most P - 1).
//             Both minimise BiObjectiveUdp (feasibility first by constrained dominance).
//   epsilon   epsilon constraint, the budget cut in E + 8 shares (E = epsilon_points):
//             two anchors (least speed, least chattering, each subject to the
//             requirements, from the paper's gains, 4 shares each); c_fast = the least
//             chattering of the feasible non-dominated archive points within 1 % of the
//             front's speed span of the fastest, c_calm = the least feasible chattering
//             (when that is not below 0.99 c_fast: the least chattering evaluated,
//             feasible or not); then for eps_j = c_fast + (c_calm - c_fast) j / (E + 1),
//             j = 1..E, minimise speed / r_1 subject to the requirements and
//             (chattering - eps_j) / eps_j <= 0 (1 share each, the last the rest), each
//             from the fastest feasible archive point with chattering <= eps_j (none: the
//             previous solve's best point). Every solve runs the study's [[tune.stage]]
//             pipeline with its caps scaled to the solve's share, and sees each
//             requirement as g_i + epsilon_margin <= 0 (the archive judges g_i <= 0).
//   weighted  one tune per weight w: J_w = w speed / r_1 + (1 - w) chattering / r_2 with
//             the study's [[tune.stage]] pipeline (its caps scaled to budget / weights),
//             requirements as in `tune` (NLopt constraints or feasibility-first).
//
// Seeds: pagmo's from splitmix64 of (seed, law, method); NLopt's from the stage seeds
// of (seed mixed with law, method and solve). Same inputs => same archive, bit for bit.
#include <atomic>
#include <cstdint>

#include "tune/pareto_law_problem.hpp"
#include "tune/pareto_settings.hpp"

namespace smctune {

/// Runs `method` into `run` (whose budget is the method's). Stops early, without
/// throwing, when `run` is interrupted.
void run_pareto_method(ParetoMethod method, const ParetoSettings& settings, std::uint64_t seed, ParetoRunLog& run,
                       EvaluationCheckpoint* log);

/// The seed of one (law, method) run.
std::uint64_t pareto_run_seed(std::uint64_t seed, LawKind law, ParetoMethod method);

}  // namespace smctune
