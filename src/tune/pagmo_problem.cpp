#include "tune/pagmo_problem.hpp"

namespace smctune {

pagmo::vector_double bi_objective_fitness(ParetoRunLog& run, const pagmo::vector_double& y) {
  const ParetoSample& s = run.evaluate(y);
  const ObjectivePair& r = run.problem().reference;
  if (!s.feasible()) return {infeasible_offset + s.violation, infeasible_offset + s.violation};
  return {s.objectives[0] / r[0], s.objectives[1] / r[1]};
}

}  // namespace smctune
