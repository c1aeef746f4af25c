#pragma once
// The [tune] settings of a study: what `smctune tune` searches and how.
//
//   [tune]
//   law = "pdprl"                  # the law whose gains are tuned (fprl | dprl | pdprl)
//   constraint = "eliminate"       # continuity k + k1 + k2 = eps1 + eps2 of the PDPRL:
//                                  #   eliminate: eps2 = k + k1 + k2 - eps1 is computed,
//                                  #     eps1 is searched as its share of k + k1 + k2
//                                  #     (eps1_share in (0, 1)), so eps2 > 0 by bounds;
//                                  #   equality: eps1 and eps2 both searched, an NLopt
//                                  #     equality constraint |residual| <= equality_tolerance
//   equality_tolerance = 1e-6      # absolute, units of the gains (equality only)
//   fixed_time = true              # alpha2 = 2 - alpha1, beta1 = 2 - beta2 (default:
//                                  #   [controller].fixed_time)
//   max_time = 0                   # s, wall-clock budget of the whole run; 0: none.
//                                  #   A time budget makes the result machine dependent.
//   nonfinite_cost = 1e6           # cost handed to NLopt when the cost is NaN or inf
//   scenario_set = "tuning"        # [scenarios] set the cost runs over (default: its default)
//   heldout_set = "heldout"        # set the tuned gains are checked on afterwards, never
//                                  #   tuned on (e.g. the random axis with a second seed)
//
//   [tune.free]                    # searched parameters: bounds, optional log scale
//   k = { lower = 0.5, upper = 30, log = true }
//   eps1_share = { lower = 0.05, upper = 0.95 }
//
//   [tune.fixed]                   # values for parameters not searched (else [controller])
//   obs_a = 0.6
//
//   [[tune.stage]]                 # the pipeline, run in order; each stage starts from the
//   algorithm = "GN_CRS2_LM"       #   best point so far (the first from the baseline gains)
//   max_evaluations = 600          # hard cap on cost evaluations of the stage (>= 1)
//   max_time = 0                   # s; 0: none
//   ftol_rel = 0                   # NLopt relative cost tolerance; 0: off
//   xtol_rel = 0                   # NLopt relative tolerance on the decision vector; 0: off
//   population = 0                 # CRS2, ISRES, ESCH, MLSL; 0: NLopt's default
//   initial_step = 0.1             # local algorithms, in unit-box units; 0: NLopt's own
//                                  #   heuristic (shrinks to the distance to a bound, so a
//                                  #   start near a bound crawls: hence the default 0.1)
//   local = "LN_BOBYQA"            # GN_MLSL_LDS, AUGLAG, AUGLAG_EQ only
//   local_max_evaluations = 100    # budget of each local run (MLSL) / subproblem (AUGLAG)
//
// The decision vector is the unit box: coordinate i maps linearly (or logarithmically)
// onto [lower_i, upper_i]. Every rule is checked when the study is read (study/
// tune_section.cpp; the cross-key rules are Validate()); a broken one throws StudyError
// "file:line:col: key 'tune.free.k.lower': rule ..., got ...".
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/reaching_law.hpp"
#include "util/rule_violation.hpp"

namespace smctune {

enum class ConstraintMode { eliminate, equality };

struct FreeParameter {
  std::string name;   // docs/parameters.md name, or eps1_share under constraint = eliminate
  double lower = 0.0;
  double upper = 1.0;
  bool log_scale = false;
  std::string at;     // file:line:col of its entry
};

struct FixedParameter {
  std::string name;
  double value = 0.0;
  std::string at;
};

struct TuneStage {
  std::string algorithm;          // a name of nlopt_algorithm.hpp
  long max_evaluations = 100;
  double max_time = 0.0;          // s, 0: none
  double ftol_rel = 0.0;
  double xtol_rel = 0.0;
  int population = 0;
  double initial_step = 0.1;      // unit-box units, 0: NLopt's heuristic
  std::string local;              // subsidiary local algorithm (MLSL, AUGLAG*)
  long local_max_evaluations = 100;
  std::string at;
};

struct TuneSettings {
  LawKind law = LawKind::pdprl;
  ConstraintMode constraint = ConstraintMode::eliminate;
  double equality_tolerance = 1e-6;
  std::optional<bool> fixed_time;             // unset: the study's [controller].fixed_time
  double max_time = 0.0;
  double nonfinite_cost = 1e6;
  std::string scenario_set;                   // empty: [scenarios].default
  std::string heldout_set;                    // empty: no held-out check
  // Fixed-time reaching constraint: sup_s0 T(s0) <= reach_time_max (s), with
  // T from `reach_time_model`: "exact" (quadrature / closed form, src/sim/reaching_time)
  // or "surrogate" (the fitted gain-space model of src/fit/gain_surrogate, needs the
  // fixed-time condition). Enforced as an exterior penalty on the cost,
  //   J += reach_time_penalty max(0, T / reach_time_max - 1),
  // which every NLopt algorithm accepts. Refused for FPRL (no finite supremum).
  std::optional<double> reach_time_max;
  std::string reach_time_model = "exact";
  double reach_time_penalty = 10.0;
  std::vector<FreeParameter> free;
  std::vector<FixedParameter> fixed;
  std::vector<TuneStage> stages;
  std::string origin;                         // file the section came from
  std::string at;                             // file:line:col of [tune]

  long total_evaluation_budget() const;

  /// The cross-key rules: at least one free parameter, none both free and fixed, the
  /// constraint mode's parameters (eps1_share under eliminate, equality-capable
  /// algorithms under equality), fixed_time's computed exponents, the reach-time model's
  /// law. Keys inside [tune] ("free.eps1", "stage[0].algorithm", ...).
  Validation Validate() const;
};

std::string_view to_string(ConstraintMode mode);

}  // namespace smctune
