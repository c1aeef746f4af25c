#pragma once
// The fixed-time reaching constraint of a [tune] table:
//
//   T_inf(gains) = sup_s0 T(s0) = int_0^inf ds / R(s)  <=  reach_time_max   (s)
//
// with T_inf from one of two models:
//   exact      reaching_time_supremum (adaptive quadrature, src/sim/reaching_time.hpp),
//              cheaper than one closed-loop simulation;
//   surrogate  the gain-space model c . features(gains) of src/fit/gain_surrogate.hpp
//              (structure outer_exact), fitted when the run starts on 300 seeded
//              admissible gain sets and scored on 200 more; PDPRL under fixed_time only.
// It enters the cost as an exterior penalty, J += w max(0, T_inf / reach_time_max - 1),
// w = reach_time_penalty, so every NLopt algorithm can use it and the feasible gains pay
// nothing. Failure behaviour: gains whose T_inf cannot be computed (non-finite, or the
// quadrature refuses them) count as T_inf = inf and pay w * 1e3, a finite penalty.
#include <cstdint>
#include <optional>

#include "control/reaching_gains.hpp"
#include "fit/gain_surrogate.hpp"
#include "tune/tune_settings.hpp"

namespace smctune {

/// The constraint evaluated at one gain set (report/ formats it as JSON).
struct ReachTimeCheck {
  bool surrogate = false;          // model: surrogate (else exact)
  double reach_time_max = 0.0;     // s
  double reach_time = 0.0;         // T_inf by the model (s); +inf when uncomputable
  double penalty = 0.0;            // finite
  double exact_reach_time = 0.0;   // T_inf by quadrature (s); +inf when uncomputable
  std::optional<SurrogateModel> model;  // the fitted surrogate, when used
};

class ReachTimeConstraint {
 public:
  /// Nothing when the settings set no reach_time_max. Throws StudyError when the
  /// surrogate is asked without the fixed-time condition.
  static std::optional<ReachTimeConstraint> from_settings(const TuneSettings& settings, bool fixed_time,
                                                          std::uint64_t seed);

  /// T_inf of the gains by the chosen model (s); +inf when it cannot be computed.
  double reach_time(const ReachingGains& gains) const;
  /// reach_time_penalty max(0, T_inf / reach_time_max - 1); finite.
  double penalty(const ReachingGains& gains) const;
  /// Every figure of the constraint at `gains` (model, limit, T_inf, penalty, exact T_inf).
  ReachTimeCheck check(const ReachingGains& gains) const;

 private:
  ReachTimeConstraint() = default;
  LawKind law_ = LawKind::pdprl;
  double max_ = 0.0;
  double weight_ = 10.0;
  std::optional<SurrogateModel> surrogate_;
};

}  // namespace smctune
