#pragma once
// The study's [objective] settings: which objectives enter the scalar cost, how each is
// aggregated over the scenario set and normalised (objectives/weighted_cost.hpp), and
// the definitions the objectives use (objectives/metric_settings.hpp):
//
//   [objective]
//   failure_weight = 10.0                  # w_fail >= 0, cost per unit failure fraction
//   baseline_law = "pdprl"                 # optional: "baseline" scales from this law's
//                                          # run for every law (comparable costs across
//                                          # laws); default: each law its own baseline
//   [objective.terms]                      # objective name = weight, or a table:
//   settling_time_x1 = { weight = 1.0, aggregate = "mean", scale = 5.0 }
//   chattering_tv    = { weight = 0.5, aggregate = "cvar", alpha = 0.9, scale = "baseline" }
//   settling_time_x3 = { weight = 1.0, aggregate = "percentile", q = 90 }
//   overshoot_x1     = 0.5                 # weight 0.5, mean, scale 1
//   [objective.metrics]
//   band_x1 = { relative = 0.02, if_zero = 1e-3 }   # or { absolute = 0.01 }; x1..x4
//   rise_from = 0.9
//   rise_to = 0.1
//   reached_threshold = 0.01
//   highpass_cutoff_hz = 20.0              # < 1 / (2 Ts) of every scenario
//   steady_window = 1.0                    # s (longer than the horizon: the whole run)
//
// aggregate: mean (default) | max | percentile (q in (0, 100], default 90) | cvar
// (alpha in (0, 1), default 0.9). scale: a number > 0 (objective units, default 1) or
// "baseline". weight >= 0. Without [objective] the cost is the mean settling_time_x1
// plus the failure term (ObjectiveSpec's defaults). study/objective_section.cpp reads it;
// bad input is refused with file:line:col, key, rule and value.
#include <optional>
#include <string>

#include "control/reaching_law.hpp"
#include "objectives/metric_settings.hpp"
#include "objectives/weighted_cost.hpp"

namespace smctune {

struct ObjectiveSpec {
  WeightedCost cost = default_cost();   // without [objective.terms]: mean settling_time_x1
  MetricSettings metrics;
  std::optional<LawKind> baseline_law;  // scales of "baseline" terms from this law (else the evaluated law)
  std::string metrics_at = "study";      // location of [objective.metrics] (or the file) for later refusals

  /// One term, mean settling_time_x1 with weight 1 and scale 1, and the failure term.
  static WeightedCost default_cost();
};

}  // namespace smctune
