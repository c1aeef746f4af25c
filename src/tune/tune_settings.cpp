#include "tune/tune_settings.hpp"

#include <algorithm>

#include "tune/nlopt_algorithm.hpp"

namespace smctune {
namespace {

bool names_parameter(const TuneSettings& s, const std::string& name) {
  return std::any_of(s.free.begin(), s.free.end(), [&](const auto& p) { return p.name == name; }) ||
         std::any_of(s.fixed.begin(), s.fixed.end(), [&](const auto& p) { return p.name == name; });
}

}  // namespace

long TuneSettings::total_evaluation_budget() const {
  long n = 0;
  for (const auto& s : stages) n += s.max_evaluations;
  return n;
}

std::string_view to_string(ConstraintMode mode) { return mode == ConstraintMode::equality ? "equality" : "eliminate"; }

Validation TuneSettings::Validate() const {
  if (free.empty()) return RuleViolation{"free", "at least one free parameter in [tune.free]", "none"};
  for (const auto& p : free)
    for (const auto& f : fixed)
      if (p.name == f.name) return RuleViolation{"fixed." + f.name, "a parameter is free or fixed, not both", f.name};

  // Constraint handling (only the PDPRL uses eps1, eps2).
  if (law == LawKind::pdprl) {
    if (constraint == ConstraintMode::eliminate) {
      for (const char* name : {"eps1", "eps2"})
        if (names_parameter(*this, name))
          return RuleViolation{std::string("free.") + name, "under constraint = \"eliminate\" eps2 = k + k1 + k2 - eps1 is computed and eps1 is set through "
                              "eps1_share = eps1 / (k + k1 + k2) in (0, 1); give eps1_share", name};
    } else {
      if (names_parameter(*this, "eps1_share"))
        return RuleViolation{"free.eps1_share", "eps1_share only under constraint = \"eliminate\"", "constraint = \"equality\""};
      for (std::size_t i = 0; i < stages.size(); ++i) {
        const NloptAlgorithmInfo* a = find_nlopt_algorithm(stages[i].algorithm);
        if (!a->accepts_equality)
          return RuleViolation{"stage[" + std::to_string(i) + "].algorithm", "constraint = \"equality\" needs an algorithm that accepts an equality constraint (" +
                     equality_capable_algorithm_names() + ")", stages[i].algorithm};
      }
    }
  } else if (names_parameter(*this, "eps1_share")) {
    return RuleViolation{"free.eps1_share", "eps1_share only with law = \"pdprl\"", "another law"};
  }
  if (fixed_time.value_or(false))
    for (const char* name : {"alpha2", "beta1"})
      if (names_parameter(*this, name))
        return RuleViolation{std::string("free.") + name, "under fixed_time alpha2 = 2 - alpha1 and beta1 = 2 - beta2 are computed, not searched or fixed", name};
  if (reach_time_max) {
    if (law == LawKind::fprl)
      return RuleViolation{"reach_time_max", "a fixed-time law (dprl or pdprl): FPRL's reaching time grows like ln s0/k", "law = \"fprl\""};
    if (reach_time_model == "surrogate" && law != LawKind::pdprl)
      return RuleViolation{"reach_time_model", "the surrogate models the PDPRL (law = \"pdprl\")", "\"surrogate\""};
  }
  return std::nullopt;
}

}  // namespace smctune
