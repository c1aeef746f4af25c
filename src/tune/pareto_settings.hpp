#pragma once
// The [pareto] settings of a study (`smctune pareto`, tune/pareto_study.hpp; every key in
// docs/pareto.md):
//
//   [pareto]
//   speed = "settling_time_x1"        # objective 1 (minimised): mean over the tuning set
//   chattering = "chattering_tv"      # objective 2 (minimised), another catalogue name
//   laws = ["fprl", "dprl", "pdprl"]  # the reaching laws whose fronts are compared
//   methods = ["nsga2", "moead", "epsilon", "weighted"]
//   budget = 600                      # evaluations of the tuning set per law and method
//   population = 24                   # NSGA-II (multiple of 4) and MOEA/D population
//   epsilon_points = 12               # epsilon-constraint solves between the two anchors
//   epsilon_margin = 0.01             # the epsilon solves ask g_i <= -margin of every
//                                     #   requirement (scaled units, docs/pareto.md)
//   weights = [0.1, 0.3, 0.5, 0.7, 0.9]   # weighted sum: one tune per weight, each in [0, 1]
//   reference = [10.0, 200.0]         # hypervolume reference point (speed, chattering),
//                                     #   objective units, common to every law and method
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/reaching_law.hpp"
#include "util/rule_violation.hpp"

namespace smctune {

enum class ParetoMethod { nsga2, moead, epsilon, weighted };

std::string_view to_string(ParetoMethod method);
std::optional<ParetoMethod> parse_pareto_method(std::string_view name);

struct ParetoSettings {
  std::string speed = "settling_time_x1";
  std::string chattering = "chattering_tv";
  std::vector<LawKind> laws = {LawKind::fprl, LawKind::dprl, LawKind::pdprl};
  std::vector<ParetoMethod> methods = {ParetoMethod::nsga2, ParetoMethod::moead, ParetoMethod::epsilon,
                                       ParetoMethod::weighted};
  long budget = 600;
  int population = 24;
  int epsilon_points = 12;
  double epsilon_margin = 0.01;
  std::vector<double> weights = {0.1, 0.3, 0.5, 0.7, 0.9};
  std::optional<std::array<double, 2>> reference;  // required (Validate)

  /// Keys: speed, chattering, laws, methods, budget, population, epsilon_points,
  /// epsilon_margin, weights, reference.
  Validation Validate() const;
};

}  // namespace smctune
