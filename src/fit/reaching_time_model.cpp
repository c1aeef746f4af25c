#include "fit/reaching_time_model.hpp"

#include "util/argument_error.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace smctune {

namespace {

[[noreturn]] void refuse(const std::string& key, const std::string& expected, double got) {
  throw_invalid_argument(key, expected, got);
}

constexpr const char* saturating_justification =
    "saturating T = T_inf (1 + (s0/s_c)^(-a n))^(-1/n): a generalised logistic in ln s0 whose "
    "two asymptotes are the true ones of a fixed-time law, T ~ s0^(1-beta) near 0 (a = 1-beta) "
    "and T_inf - T ~ s0^(1-p) far away (a n = p-1), with T_inf a parameter and n the knee sharpness";
constexpr const char* two_stage_justification =
    "two_stage T = T_inf [w S(s0; c1, a1, n1) + (1-w) S(s0; c2, a2, n2)], S(s; c, a, n) = "
    "(1 + (s/c)^(-a n))^(-1/n): the PDPRL reaches in the paper's stages (19) below 1/e, (17) on "
    "[1/e, 1) and (15) beyond 1, and the switch of k3, k4 at 1/e makes the slope of ln T jump; "
    "a near-field and a far-field saturating stage follow both knees (one stage leaves ~9 %)";
constexpr const char* logarithmic_justification =
    "logarithmic T = A ln(1 + B s0^a): the closed form of FPRL (A = 1/(k(1-r1)), B = k/k2, "
    "a = 1-r1), which is finite-time near 0 (T ~ A B s0^a) and grows like ln(s0)/k (no supremum)";

template <std::size_t N>
struct RelativeResidual {
  ReachingTimeModelForm form;
  double s0;
  double t;
  int* invalid;

  template <class T>
  bool operator()(const T* p, T* residual) const {
    using std::isfinite;
    bool inside = form != ReachingTimeModelForm::two_stage || p[1] < 1.0;
    for (std::size_t i = 0; i < N; ++i) inside = inside && p[i] > 0.0 && isfinite(p[i]);
    if (!inside) {
      ++*invalid;
      return false;
    }
    residual[0] = (reaching_time_model_value(form, p, s0) - t) / t;
    if (!isfinite(residual[0])) {
      ++*invalid;
      return false;
    }
    return true;
  }
};

const char* justification_of(ReachingTimeModelForm form) {
  switch (form) {
    case ReachingTimeModelForm::saturating: return saturating_justification;
    case ReachingTimeModelForm::two_stage: return two_stage_justification;
    case ReachingTimeModelForm::logarithmic: break;
  }
  return logarithmic_justification;
}

void check_data(std::span<const double> s0, std::span<const double> t) {
  if (s0.size() != t.size())
    refuse("t", "as many reaching times as s0 values (" + std::to_string(s0.size()) + ")",
           static_cast<double>(t.size()));
  if (s0.size() < 4) refuse("s0", "at least 4 grid points", static_cast<double>(s0.size()));
  for (std::size_t i = 0; i < s0.size(); ++i) {
    if (!(s0[i] > 0.0) || !std::isfinite(s0[i])) refuse("s0", "positive finite values", s0[i]);
    if (i > 0 && !(s0[i] > s0[i - 1])) refuse("s0", "increasing values", s0[i]);
    if (!(t[i] > 0.0) || !std::isfinite(t[i])) refuse("t", "positive finite reaching times", t[i]);
  }
}

// Dense QR Levenberg-Marquardt to tolerances near machine precision, on one thread
// (deterministic, and the residuals' invalid-evaluation counter is not shared), silent.
ceres::Solver::Options solver_options_of(const ReachingTimeFitOptions& options) {
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = 1e-15;
  solver_options.gradient_tolerance = 1e-15;
  solver_options.parameter_tolerance = 1e-14;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  return solver_options;
}

template <std::size_t N>
ReachingTimeModelFit solve(ReachingTimeModelForm form, std::span<const double> s0, std::span<const double> t,
                           std::vector<double> params, const ReachingTimeFitOptions& options) {
  ReachingTimeModelFit fit;
  fit.form = form;
  fit.justification = justification_of(form);
  const std::vector<std::string> names = parameter_names(form);
  // An initial point Ceres cannot evaluate ends the fit before it starts (reported).
  for (std::size_t i = 0; i < s0.size(); ++i) {
    if (!evaluate_reaching_time_model(form, params, s0[i])) {
      ++fit.invalid_evaluations;
      fit.termination = "initial parameters outside the model's domain or non-finite: not started";
      for (std::size_t j = 0; j < N; ++j)
        fit.parameters.push_back({names[j], std::isfinite(params[j]) ? params[j] : 0.0, std::nullopt});
      return fit;
    }
  }
  ceres::Problem problem;
  for (std::size_t i = 0; i < s0.size(); ++i) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativeResidual<N>, 1, static_cast<int>(N)>(
        new RelativeResidual<N>{form, s0[i], t[i], &fit.invalid_evaluations});
    ceres::LossFunction* loss = options.robust ? new ceres::CauchyLoss(options.robust_scale) : nullptr;
    problem.AddResidualBlock(cost, loss, params.data());
  }
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options_of(options), &problem, &summary);
  fit.termination = summary.BriefReport();
  fit.final_cost = summary.final_cost;

  for (std::size_t i = 0; i < N; ++i) fit.parameters.push_back({names[i], params[i], std::nullopt});

  // Residuals at the solution, in double, independently of Ceres' cost.
  double max_rel = 0.0, sum_sq = 0.0;
  bool finite = summary.IsSolutionUsable();
  for (std::size_t i = 0; i < s0.size() && finite; ++i) {
    const std::optional<double> m = evaluate_reaching_time_model(form, params, s0[i]);
    if (!m) {
      ++fit.invalid_evaluations;
      finite = false;
      break;
    }
    const double rel = (*m - t[i]) / t[i];
    max_rel = std::max(max_rel, std::abs(rel));
    sum_sq += rel * rel;
  }
  fit.usable = finite;
  if (!finite) {
    for (auto& p : fit.parameters)
      if (!std::isfinite(p.value)) p.value = 0.0;  // never NaN; usable = false says why
    return fit;
  }
  fit.max_relative_residual = max_rel;
  fit.rms_relative_residual = std::sqrt(sum_sq / static_cast<double>(s0.size()));

  // Standard errors: (J^T J)^-1 from ceres::Covariance, scaled by the residual variance
  // sigma^2 = sum r^2 / (m - p) (Ceres assumes unit-variance residuals).
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  covariance_options.null_space_rank = -1;  // pseudo-inverse would hide deficiency: refuse instead
  covariance_options.min_reciprocal_condition_number = 1e-14;
  ceres::Covariance covariance(covariance_options);
  std::vector<std::pair<const double*, const double*>> blocks{{params.data(), params.data()}};
  if (s0.size() > N && covariance.Compute(blocks, &problem)) {
    std::array<double, N * N> cov{};
    if (covariance.GetCovarianceBlock(params.data(), params.data(), cov.data())) {
      const double sigma2 = 2.0 * summary.final_cost / static_cast<double>(s0.size() - N);
      for (std::size_t i = 0; i < N; ++i) {
        const double var = cov[i * N + i] * sigma2;
        if (var >= 0.0 && std::isfinite(var)) fit.parameters[i].standard_error = std::sqrt(var);
      }
    }
  }
  return fit;
}

}  // namespace

std::string_view to_string(ReachingTimeModelForm form) {
  switch (form) {
    case ReachingTimeModelForm::saturating: return "saturating";
    case ReachingTimeModelForm::two_stage: return "two_stage";
    case ReachingTimeModelForm::logarithmic: break;
  }
  return "logarithmic";
}

ReachingTimeModelForm model_form_for(LawKind law) {
  switch (law) {
    case LawKind::fprl: return ReachingTimeModelForm::logarithmic;
    case LawKind::dprl: return ReachingTimeModelForm::saturating;
    case LawKind::pdprl: break;
  }
  return ReachingTimeModelForm::two_stage;
}

std::size_t parameter_count(ReachingTimeModelForm form) { return parameter_names(form).size(); }

std::vector<std::string> parameter_names(ReachingTimeModelForm form) {
  switch (form) {
    case ReachingTimeModelForm::saturating: return {"T_inf", "s_c", "a", "n"};
    case ReachingTimeModelForm::two_stage: return {"T_inf", "w", "c1", "a1", "n1", "c2", "a2", "n2"};
    case ReachingTimeModelForm::logarithmic: break;
  }
  return {"A", "B", "a"};
}

bool in_model_domain(ReachingTimeModelForm form, std::span<const double> params) {
  if (params.size() != parameter_count(form)) return false;
  for (double p : params)
    if (!(p > 0.0) || !std::isfinite(p)) return false;
  return form != ReachingTimeModelForm::two_stage || params[1] < 1.0;
}

std::optional<double> evaluate_reaching_time_model(ReachingTimeModelForm form, std::span<const double> params,
                                                   double s0) {
  if (!in_model_domain(form, params)) return std::nullopt;
  if (!(s0 > 0.0) || !std::isfinite(s0)) return std::nullopt;
  const double value = reaching_time_model_value(form, params.data(), s0);
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

Validation ReachingTimeFitOptions::Validate() const {
  if (!(robust_scale > 0.0) || !std::isfinite(robust_scale))
    return RuleViolation{"robust_scale", "a positive finite relative residual", number_text(robust_scale)};
  if (max_iterations < 1) return RuleViolation{"max_iterations", "at least 1", std::to_string(max_iterations)};
  return std::nullopt;
}

std::vector<double> ReachingTimeModelFit::values() const {
  std::vector<double> v;
  for (const auto& p : parameters) v.push_back(p.value);
  return v;
}

std::optional<double> ReachingTimeModelFit::operator()(double s0) const {
  if (!usable) return std::nullopt;
  return evaluate_reaching_time_model(form, values(), s0);
}

std::vector<double> initial_parameters(ReachingTimeModelForm form, std::span<const double> s0,
                                       std::span<const double> t) {
  check_data(s0, t);
  const std::size_t m = s0.size();
  // Small-s0 exponent from the first two points (T ~ c s0^a there).
  double a = std::log(t[1] / t[0]) / std::log(s0[1] / s0[0]);
  a = std::clamp(a, 0.05, 1.0);
  if (form == ReachingTimeModelForm::logarithmic) {
    // Far field T ~ A a ln s0 + const: slope in ln s0 of the last two points.
    const double slope = (t[m - 1] - t[m - 2]) / std::log(s0[m - 1] / s0[m - 2]);
    const double big_a = std::max(slope / a, 1e-6);
    const double b = std::max(t[0] / (big_a * std::pow(s0[0], a)), 1e-12);
    return {big_a, b, a};
  }
  // Saturating: T_inf a little above the last value; tail exponent a n from the decay
  // of T_inf - T over the last points; s_c from the small-s0 asymptote T_inf (s0/s_c)^a.
  const double t_inf = t[m - 1] * 1.001;
  const double gap1 = std::max(t_inf - t[m - 1], 1e-300), gap2 = std::max(t_inf - t[m - 3], 1e-300);
  double tail = std::log(gap2 / gap1) / std::log(s0[m - 1] / s0[m - 3]);
  tail = std::clamp(tail, 0.05, 5.0);
  const double n = std::clamp(tail / a, 0.1, 20.0);
  const double s_c = s0[0] * std::pow(t_inf / t[0], 1.0 / a);
  if (form == ReachingTimeModelForm::saturating) return {t_inf, s_c, a, n};
  // Two stages: an even split, the near stage's knee below s_c with the small-s0
  // exponent, the far stage's above it and steeper (it starts where the near one ends).
  return {t_inf, 0.5, 0.5 * s_c, a, n, 2.0 * s_c, 1.5 * a, 1.0};
}

ReachingTimeModelFit fit_reaching_time_model(ReachingTimeModelForm form, std::span<const double> s0,
                                             std::span<const double> t, std::span<const double> initial,
                                             const ReachingTimeFitOptions& options) {
  check_data(s0, t);
  if (auto broken = options.Validate()) throw_invalid_argument(*broken);
  std::vector<double> params(initial.begin(), initial.end());
  if (params.empty()) params = initial_parameters(form, s0, t);
  if (params.size() != parameter_count(form))
    refuse("initial", "as many parameters as the model has (" + std::to_string(parameter_count(form)) + ")",
           static_cast<double>(params.size()));
  if (form == ReachingTimeModelForm::two_stage && initial.empty()) {
    // The two stages can be labelled either way and the cost has several basins: start
    // from both orderings of the knees around the data's s_c and keep the better fit.
    const double t_inf = params[0], s_c = params[2] / 0.5, a = params[3], n = params[4];
    const std::vector<std::vector<double>> starts = {
        {t_inf, 0.5, s_c, a, n, 0.25 * s_c, 4.0 * a, 1.0},
        {t_inf, 0.5, 0.5 * s_c, a, n, 2.0 * s_c, 1.5 * a, 1.0},
    };
    ReachingTimeModelFit best;
    int invalid = 0;
    for (const auto& start : starts) {
      ReachingTimeModelFit candidate = solve<8>(form, s0, t, start, options);
      invalid += candidate.invalid_evaluations;
      if (!best.usable || (candidate.usable && candidate.final_cost < best.final_cost)) best = std::move(candidate);
    }
    best.invalid_evaluations = invalid;
    return best;
  }
  switch (form) {
    case ReachingTimeModelForm::saturating: return solve<4>(form, s0, t, std::move(params), options);
    case ReachingTimeModelForm::two_stage: return solve<8>(form, s0, t, std::move(params), options);
    case ReachingTimeModelForm::logarithmic: break;
  }
  return solve<3>(form, s0, t, std::move(params), options);
}

}  // namespace smctune
