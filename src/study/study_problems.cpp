#include "study/study_problems.hpp"

#include <toml++/toml.h>

#include "util/study_error.hpp"

namespace smctune {

TuneProblem tune_problem(const Study& study, const BackendOptions& backend) {
  if (!study.tune)
    throw StudyError(study.origin() + ": key 'tune': rule `smctune tune` needs a [tune] section, got none");
  const TuneSettings& settings = *study.tune;
  std::optional<EvaluationInputs> heldout;
  if (!settings.heldout_set.empty()) {
    heldout = evaluation_inputs(study, settings.heldout_set);
    heldout->backend = backend;
  }
  EvaluationInputs tuning = evaluation_inputs(study, settings.scenario_set);
  tuning.backend = backend;
  TuneProblem problem = TuneProblem::build(study.name, study.search_seed, settings, study.controller, study.fixed_time, tuning,
                                           heldout, study.requirements);
  // On a rig, the held-out set also without it: what the ideal model would have said.
  const bool on_rig = !study.simulation.rig.ideal() || study.controller.velocity.kind != VelocityEstimate::exact;
  if (heldout && on_rig) {
    EvaluationInputs ideal = *heldout;
    ideal.ideal_loop = true;
    problem.heldout_ideal = std::make_shared<const Evaluator>(ideal);
    problem.robustness = *heldout;
  }
  return problem;
}

ParetoProblem pareto_problem(const Study& study, const BackendOptions& backend) {
  if (!study.pareto)
    throw StudyError(study.origin() + ": key 'pareto': rule `smctune pareto` needs a [pareto] section, got none");
  if (!study.tune)
    throw StudyError(study.origin() +
                     ": key 'tune': rule `smctune pareto` searches with the study's [tune] section, got none");
  ParetoProblem p;
  p.study = study.name;
  p.seed = study.search_seed;  // the methods' seeds; the scenarios keep study.seed
  p.settings = *study.pareto;
  p.tune = *study.tune;
  p.baseline = study.controller;
  p.study_fixed_time = study.fixed_time;
  p.tuning = evaluation_inputs(study, p.tune.scenario_set);
  p.tuning.backend = backend;
  if (!p.tune.heldout_set.empty()) {
    p.heldout = evaluation_inputs(study, p.tune.heldout_set);
    p.heldout->backend = backend;
  }
  p.requirements = study.requirements;
  return p;
}

ReachingFitInputs reaching_fit_inputs(const Study& study) {
  ReachingFitInputs in;
  in.study = study.name;
  in.seed = study.search_seed;  // the surrogate's gain samples; the scenarios keep study.seed
  in.settings = study.fit;
  in.laws = study.laws;
  in.closed_loop = study.closed_loop(study.laws.front());
  if (in.settings.closed_loop) in.scenarios = resolve_scenario_set(study, in.settings.scenario_set);
  return in;
}

std::string toml_library_version() {
  return std::to_string(TOML_LIB_MAJOR) + "." + std::to_string(TOML_LIB_MINOR) + "." + std::to_string(TOML_LIB_PATCH);
}

}  // namespace smctune
