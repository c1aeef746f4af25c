#pragma once
// Parametric models of the reaching time T(s0) of s' = -R(s), fitted
// with Ceres (automatic differentiation) to the exact curve of reaching_time_curve.hpp.
//
// Why these forms. A law with R ~ C s^beta near 0 (beta < 1) and R ~ K s^p far away has
//   T(s0) ~ s0^(1-beta) / (C (1-beta))                  as s0 -> 0,
//   T(s0) ~ T_inf - s0^(1-p) / (K (p-1))                as s0 -> inf   (p > 1, fixed time),
//   T(s0) ~ ln(s0) / K                                  as s0 -> inf   (p = 1, FPRL).
// With the stage S(s0; c, a, n) = (1 + (s0/c)^(-a n))^(-1/n), a generalised logistic in
// ln s0 that is (s0/c)^a for s0 << c and 1 - (s0/c)^(-a n)/n for s0 >> c:
//  * saturating (DPRL):  T = T_inf S(s0; s_c, a, n),  params T_inf, s_c, a, n.
//    One knee between the two power laws of R: a plays 1 - beta and a n plays p - 1, so
//    both asymptotes of the true curve are in the family, with T_inf a parameter.
//  * two_stage (PDPRL):  T = T_inf [w S(s0; c1, a1, n1) + (1 - w) S(s0; c2, a2, n2)],
//    params T_inf, w, c1, a1, n1, c2, a2, n2 (0 < w < 1). The PDPRL reaches in the paper's
//    stages, (19) below 1/e, (17) on [1/e, 1), (15) beyond 1, and the switch of k3, k4 at
//    1/e makes the slope of ln T jump (from 1 - beta2 upwards): one knee cannot follow
//    both the near-field stage and the far-field one (a single stage leaves 9 % on the
//    paper's gains), a sum of two saturating stages does (1.6 %), T_inf still a parameter.
//  * logarithmic (FPRL):  T = A ln(1 + B s0^a),  params A, B, a.
//    The closed form of FPRL itself: w = s^(1-r1) gives T = ln(1 + (k/k2) s0^(1-r1))/(k(1-r1)),
//    i.e. A = 1/(k(1-r1)), B = k/k2, a = 1-r1; it grows like A a ln s0 = ln(s0)/k.
// Residuals are relative, (model - T)/T, so the fit minimises what is reported (the
// maximum relative residual on the grid). Optional robust loss: Cauchy on that residual.
//
// Failure behaviour: a residual that is non-finite, or parameters outside the model's
// domain (any parameter <= 0, or w >= 1), make the cost functor return false; Ceres rejects that
// trial step, and the fit counts it in invalid_evaluations. A fit whose final evaluation
// is invalid is reported with usable = false; no field is ever NaN (standard errors are
// nullopt when the covariance is rank deficient). Bad data (sizes differ, s0 or T not
// positive and finite) throws std::invalid_argument ("key: expected ..., got ...").
#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "control/reaching_gains.hpp"
#include "util/rule_violation.hpp"

namespace smctune {

enum class ReachingTimeModelForm { saturating, two_stage, logarithmic };

std::string_view to_string(ReachingTimeModelForm form);

/// The form fitted for a law: logarithmic (FPRL), saturating (DPRL), two_stage (PDPRL).
ReachingTimeModelForm model_form_for(LawKind law);

/// Number of parameters of a form (4 saturating, 8 two_stage, 3 logarithmic) and their names.
std::size_t parameter_count(ReachingTimeModelForm form);
std::vector<std::string> parameter_names(ReachingTimeModelForm form);

/// ln(1 + e^z) without overflow, for double and ceres::Jet.
template <class T>
T softplus(const T& z) {
  using std::exp;
  using std::log1p;
  if (z > 0.0) return z + log1p(exp(-z));
  return log1p(exp(z));
}

/// One saturating stage S(s0; c, a, n) = (1 + (s0/c)^(-a n))^(-1/n), c, a, n > 0.
template <class T>
T saturating_stage(double s0, const T& c, const T& a, const T& n) {
  using std::exp;
  using std::log;
  const T x = std::log(s0) - log(c);
  return exp(-softplus(T(-a * n * x)) / n);
}

/// Saturating model, p = {T_inf, s_c, a, n}; requires every p > 0 and s0 > 0.
template <class T>
T saturating_reaching_time(const T* p, double s0) {
  return p[0] * saturating_stage(s0, p[1], p[2], p[3]);
}

/// Two-stage saturating model, p = {T_inf, w, c1, a1, n1, c2, a2, n2}; p > 0, w < 1.
template <class T>
T two_stage_reaching_time(const T* p, double s0) {
  return p[0] * (p[1] * saturating_stage(s0, p[2], p[3], p[4]) +
                 (1.0 - p[1]) * saturating_stage(s0, p[5], p[6], p[7]));
}

/// Logarithmic model, p = {A, B, a}; requires every p > 0 and s0 > 0.
template <class T>
T logarithmic_reaching_time(const T* p, double s0) {
  using std::exp;
  using std::log1p;
  return p[0] * log1p(p[1] * exp(p[2] * std::log(s0)));
}

/// The model of `form` at s0 (parameters unchecked; see evaluate_reaching_time_model).
template <class T>
T reaching_time_model_value(ReachingTimeModelForm form, const T* p, double s0) {
  switch (form) {
    case ReachingTimeModelForm::saturating: return saturating_reaching_time(p, s0);
    case ReachingTimeModelForm::two_stage: return two_stage_reaching_time(p, s0);
    case ReachingTimeModelForm::logarithmic: break;
  }
  return logarithmic_reaching_time(p, s0);
}

/// True when p lies in the domain of `form` (all > 0 and finite; w < 1 for two_stage).
bool in_model_domain(ReachingTimeModelForm form, std::span<const double> params);

/// Model value at s0, or nullopt when the parameters are outside the domain or the
/// value is not finite (the "invalid evaluation" of the fits).
std::optional<double> evaluate_reaching_time_model(ReachingTimeModelForm form, std::span<const double> params,
                                                   double s0);

struct ReachingTimeFitOptions {
  bool robust = false;         // Cauchy loss on the relative residual
  double robust_scale = 0.02;  // relative residual at which the Cauchy loss bends
  int max_iterations = 500;

  /// The first broken rule (robust_scale positive and finite, max_iterations >= 1); the
  /// fit throws std::invalid_argument with it.
  Validation Validate() const;
};

struct ParameterEstimate {
  std::string name;
  double value = 0.0;
  std::optional<double> standard_error;  // sqrt of ceres::Covariance diagonal x residual variance
};

struct ReachingTimeModelFit {
  ReachingTimeModelForm form = ReachingTimeModelForm::saturating;
  std::vector<ParameterEstimate> parameters;
  std::optional<double> max_relative_residual;  // max |model - T|/T on the grid
  std::optional<double> rms_relative_residual;
  int invalid_evaluations = 0;  // rejected evaluations (non-finite or out of domain)
  double final_cost = 0.0;      // Ceres cost, 1/2 sum of squared (robustified) residuals
  bool usable = false;          // Ceres reached a usable solution, final residuals finite
  std::string termination;      // Ceres Solver::Summary::BriefReport()
  std::string justification;    // why this form (the file comment, one paragraph)

  std::vector<double> values() const;
  /// Model at s0; nullopt if unusable or outside the domain.
  std::optional<double> operator()(double s0) const;
};

/// Initial parameters read off the data alone (asymptotic slopes at the grid's ends);
/// s0 increasing, at least 4 points.
std::vector<double> initial_parameters(ReachingTimeModelForm form, std::span<const double> s0,
                                       std::span<const double> t);

/// Fits `form` to (s0, t) from `initial` (empty: initial_parameters(form, s0, t)).
ReachingTimeModelFit fit_reaching_time_model(ReachingTimeModelForm form, std::span<const double> s0,
                                             std::span<const double> t, std::span<const double> initial = {},
                                             const ReachingTimeFitOptions& options = {});

}  // namespace smctune
