#pragma once
// pagmo user-defined problems (UDPs) over smctune's unit-box decision space. pagmo
// calls fitness() one point at a time from the evolving thread (no batch evaluator, no
// thread islands are used), so the order of evaluations is the algorithm's own and the
// project's evaluator (TBB over candidates and scenarios, MPI blocks) makes each value the
// same bits at any thread or rank count.
//
// BiObjectiveUdp: f = (speed / r_1, chattering / r_2) for a feasible point (r: the
// study's reference point), and f = (M + v, M + v), M = 1e6, for an infeasible one (v
// its total requirement violation). Every feasible point (f < M) then dominates every
// infeasible one, and infeasible points rank by v: Deb's constrained dominance
// (feasibility first) for algorithms that take no constraints (NSGA-II, MOEA/D).
//
// ScalarUdp: one objective through a callback (the `tune` stages cmaes, xnes, sade, pso).
//
// Both answer through GenerationReplay (tune/generation_replay.hpp), which evaluates a
// generation's points together and hands the algorithm the sequential run's answers.
#include <functional>
#include <string>
#include <utility>

#include <pagmo/types.hpp>

#include "tune/generation_replay.hpp"
#include "tune/pareto_law_problem.hpp"

namespace smctune {

inline constexpr double infeasible_offset = 1e6;

/// f of y for BiObjectiveUdp, from the run's evaluation of y (the replay's commit).
pagmo::vector_double bi_objective_fitness(ParetoRunLog& run, const pagmo::vector_double& y);

struct BiObjectiveUdp {
  GenerationReplay* replay = nullptr;
  std::size_t dimension = 1;

  pagmo::vector_double fitness(const pagmo::vector_double& y) const { return replay->fitness(y); }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
  std::string get_name() const { return "smctune speed-versus-chattering"; }
};

struct ScalarUdp {
  const std::function<double(const pagmo::vector_double&)>* cost = nullptr;
  std::size_t dimension = 1;

  pagmo::vector_double fitness(const pagmo::vector_double& y) const { return {(*cost)(y)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
  std::string get_name() const { return "smctune tuning cost"; }
};

}  // namespace smctune
