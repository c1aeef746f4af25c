#pragma once
// A study's typed inputs for each verb's library call: what `tune`, `pareto` and `fit`
// run on, built from the settings the study file was read into. Throws StudyError when
// the study lacks the section the verb needs or a set does not resolve (before anything
// is written).
#include <string>

#include "fit/reaching_fit_study.hpp"
#include "study/study.hpp"
#include "tune/pareto_study.hpp"
#include "tune/tune_study.hpp"

namespace smctune {

/// The [tune] run: its settings, space, tuning and held-out evaluators.
/// `backend`: the simulator of both evaluators (not a study key: `--backend`).
TuneProblem tune_problem(const Study& study, const BackendOptions& backend = {});

/// The [pareto] sweep over the [tune] search space.
ParetoProblem pareto_problem(const Study& study, const BackendOptions& backend = {});

/// The [fit] run: its settings, the study's laws, closed loop and (closed_loop on) set.
ReachingFitInputs reaching_fit_inputs(const Study& study);

/// The version of the TOML reader (provenance): "major.minor.patch".
std::string toml_library_version();

}  // namespace smctune
