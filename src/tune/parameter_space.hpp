#pragma once
// The search space of `smctune tune`: the map from a decision vector y in the unit box
// [0, 1]^n onto a ControllerSpec (the constraint holds by construction).
//
//   coordinate i:  v_i = lower_i + y_i (upper_i - lower_i)                   (linear)
//                  v_i = exp(ln lower_i + y_i (ln upper_i - ln lower_i))     (log = true)
//                  clamped to [lower_i, upper_i] against rounding.
//   other parameters: [tune.fixed], else the study's [controller] values.
//   constraint = eliminate (PDPRL): S = k + k1 + k2, eps1 = eps1_share S rounded to the
//     grid of ulp(S) and kept in [ulp, S - ulp], eps2 = S - eps1. On that grid S - eps1
//     is exact, so eps2 > 0 and k + k1 + k2 - (eps1 + eps2) is exactly 0. If eps1_share
//     is not searched it is the baseline's share eps1 / (k + k1 + k2) (or [tune.fixed]).
//   constraint = equality: eps1, eps2 searched like any gain; the residual is handed to
//     NLopt as an equality constraint (continuity_residual of the mapped point).
//   fixed_time: alpha1, beta2 rounded to multiples of 2^-52 (exactly representable in
//     (0, 1)), alpha2 = 2 - alpha1, beta1 = 2 - beta2, both exact: residuals exactly 0.
//
// Failure behaviour: build() refuses with StudyError (file:line:col, key, rule, value).
#include <span>
#include <string>
#include <vector>

#include "sim/simulation.hpp"
#include "tune/tune_settings.hpp"

namespace smctune {

struct SpaceCoordinate {
  std::string name;
  double lower = 0.0;
  double upper = 1.0;
  bool log_scale = false;

  double value(double y) const;     // y in [0, 1] -> natural units
  double decision(double v) const;  // natural units -> y, clamped to [0, 1]
};

class ParameterSpace {
 public:
  /// The space of `settings` around `baseline` (the study's controller); fixed_time
  /// unset in the settings falls back to `study_fixed_time` ([controller].fixed_time).
  /// Throws StudyError.
  static ParameterSpace build(const ControllerSpec& baseline, bool study_fixed_time, const TuneSettings& settings);

  std::size_t dimension() const { return coordinates_.size(); }
  const std::vector<SpaceCoordinate>& coordinates() const { return coordinates_; }
  LawKind law() const { return law_; }
  ConstraintMode constraint() const { return constraint_; }
  bool fixed_time() const { return fixed_time_; }
  bool eliminates_eps2() const { return law_ == LawKind::pdprl && constraint_ == ConstraintMode::eliminate; }
  bool has_equality_constraint() const { return law_ == LawKind::pdprl && constraint_ == ConstraintMode::equality; }

  /// The controller at decision vector y (size dimension(), entries in [0, 1]).
  ControllerSpec controller(std::span<const double> y) const;

  /// The decision vector closest to `spec` (each coordinate clamped into its bounds);
  /// eps1_share is read as eps1 / (k + k1 + k2).
  std::vector<double> decision(const ControllerSpec& spec) const;

  /// The searched values at y, in coordinate order (natural units).
  std::vector<double> values(std::span<const double> y) const;

  /// The baseline: the study's controller with law() (its gains as written).
  const ControllerSpec& baseline() const { return baseline_; }

 private:
  std::vector<SpaceCoordinate> coordinates_;
  ControllerSpec base_;      // fixed values applied; free ones overwritten per point
  ControllerSpec baseline_;  // the study's controller, unmodified but for the law
  double fixed_eps1_share_ = 0.5;
  LawKind law_ = LawKind::pdprl;
  ConstraintMode constraint_ = ConstraintMode::eliminate;
  bool fixed_time_ = false;
};

/// eps1 on the ulp(S) grid strictly inside (0, S), for S = k + k1 + k2 > 0.
double eps1_on_continuity_grid(double share, double S);

/// a in (0, 1) rounded to a multiple of 2^-52 and kept inside (0, 1).
double on_fixed_time_grid(double a);

}  // namespace smctune
