#pragma once
// Requirements: limits on aggregated objectives over a scenario set, treated as
// constraints (never as weights). A study's [requirements] table (parsed in
// src/study/requirements_section.cpp, documented in docs/requirements.md) lists, per
// objective of the catalogue (objectives/objective_catalog.hpp), an aggregate over the
// set (mean, max, percentile q, CVaR alpha; objectives/ensemble_reducers.hpp) and an
// upper and/or a lower limit:
//
//   A(gains)  <=  L_max      (max)        A(gains)  >=  L_min      (min)
//
// A limit is an absolute number (the objective's units), "baseline" (the same aggregate
// of the study's own gains on the same set: "no worse than the paper's gains"), or
// { baseline = f } (f times it, f > 0). Baseline limits are resolved per scenario set,
// against the baseline gains' value on that set.
//
// Each limit becomes one scaled constraint, holding iff g <= 0:
//
//   g = (A - L) / S  for max,   g = (L - A) / S  for min,   S = |L| (1 if |L| < 1e-12),
//
// so g is the violation (or, negated, the margin) as a fraction of the limit. The gains
// are feasible iff every g <= 0; their total violation is sum_i max(0, g_i).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "evaluate/evaluator.hpp"
#include "objectives/ensemble_reducers.hpp"
#include "util/rule_violation.hpp"

namespace smctune {

enum class LimitSense { at_most, at_least };  // `max`: A <= L; `min`: A >= L

std::string_view to_string(LimitSense sense);  // "max" | "min"

struct RequirementLimit {
  bool relative_to_baseline = false;  // false: `value` is the limit (objective units)
  double value = 0.0;                 // absolute limit, or the factor f > 0 of the baseline
};

struct Requirement {
  std::string objective;                 // catalogue name
  Aggregate aggregate;                   // default mean
  std::optional<RequirementLimit> max;   // A <= L_max
  std::optional<RequirementLimit> min;   // A >= L_min

  /// The first broken rule (key relative to [requirements], e.g. "max_abs_u.max").
  Validation Validate() const;
};

struct RequirementsSpec {
  std::vector<Requirement> requirements;  // in the study's order

  bool empty() const { return requirements.empty(); }
  bool needs_baseline() const;
  Validation Validate() const;
};

/// One limit with its value resolved on a set: what the tuner constrains.
struct ResolvedLimit {
  std::size_t objective = 0;  // catalogue index
  Aggregate aggregate;
  LimitSense sense = LimitSense::at_most;
  RequirementLimit written;   // as the study wrote it
  double limit = 0.0;         // L, objective units
  double scale = 1.0;         // S

  /// "max_abs_u max <= baseline" style label (outputs).
  std::string label() const;
};

/// The limits of a spec on one set; `baseline` is the baseline gains' evaluation on that
/// set (required when spec.needs_baseline(), else may be null; std::invalid_argument).
std::vector<ResolvedLimit> resolve_requirements(const RequirementsSpec& spec, const Evaluation* baseline);

struct RequirementMargin {
  ResolvedLimit limit;
  double value = 0.0;   // A of the evaluated gains
  double g = 0.0;       // scaled constraint value, <= 0 holds
  bool holds = true;
};

struct RequirementCheck {
  std::vector<RequirementMargin> margins;  // one per resolved limit
  bool feasible = true;                    // every g <= 0
  double total_violation = 0.0;            // sum max(0, g)
};

/// A of one objective over an evaluation's (failure-penalised) per-scenario values.
double requirement_aggregate(const Evaluation& evaluation, std::size_t objective, const Aggregate& how);

/// Every limit checked on an evaluation of the same set.
RequirementCheck check_requirements(const std::vector<ResolvedLimit>& limits, const Evaluation& evaluation);

}  // namespace smctune
