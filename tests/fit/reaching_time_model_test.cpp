// Ceres fits of the T(s0) models: recovery of known parameters from
// synthetic data, the exact FPRL closed form, the 2 % target on the paper's gains, the
// robust loss, and invalid evaluations reported (never NaN).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "fit/reaching_time_curve.hpp"
#include "fit/reaching_time_model.hpp"

using namespace smctune;

namespace {

/// Synthetic data from a model: T_i = M(s0_i) (1 + noise e_i), e_i ~ N(0, 1), seeded.
std::vector<double> synthetic(ReachingTimeModelForm form, const std::vector<double>& params,
                              const std::vector<double>& grid, double noise, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<double> t;
  for (double s0 : grid) t.push_back(*evaluate_reaching_time_model(form, params, s0) * (1.0 + noise * normal(rng)));
  return t;
}

bool all_finite(const ReachingTimeModelFit& fit) {
  bool ok = true;
  for (const auto& p : fit.parameters) {
    ok = ok && std::isfinite(p.value);
    if (p.standard_error) ok = ok && std::isfinite(*p.standard_error);
  }
  if (fit.max_relative_residual) ok = ok && std::isfinite(*fit.max_relative_residual);
  return ok;
}

}  // namespace

TEST_CASE("Ceres recovers known parameters from synthetic data with small noise", "[fit][model]") {
  const std::vector<double> grid = log_grid(1e-3, 1e6, 91);
  const double noise = 1e-3;
  struct Case {
    ReachingTimeModelForm form;
    std::vector<double> truth;
  };
  for (const Case& c : {Case{ReachingTimeModelForm::saturating, {0.5, 3.0, 0.6, 2.0}},
                        Case{ReachingTimeModelForm::logarithmic, {0.8, 0.3, 0.6}},
                        Case{ReachingTimeModelForm::two_stage, {0.4, 0.7, 2.0, 0.6, 1.5, 0.8, 2.5, 0.9}}}) {
    CAPTURE(to_string(c.form));
    const std::vector<double> t = synthetic(c.form, c.truth, grid, noise, 7);
    const ReachingTimeModelFit fit = fit_reaching_time_model(c.form, grid, t);
    REQUIRE(fit.usable);
    REQUIRE(fit.parameters.size() == c.truth.size());
    for (std::size_t i = 0; i < c.truth.size(); ++i) {
      CAPTURE(fit.parameters[i].name, fit.parameters[i].value, c.truth[i]);
      REQUIRE(fit.parameters[i].standard_error.has_value());
      // Within 5 standard errors of the truth, and the standard error itself small.
      CHECK(std::abs(fit.parameters[i].value - c.truth[i]) <= 5.0 * *fit.parameters[i].standard_error);
      CHECK(*fit.parameters[i].standard_error <= 0.05 * c.truth[i]);
    }
    CHECK(*fit.rms_relative_residual == Approx(noise).epsilon(0.3));  // the noise, not more
  }
}

TEST_CASE("logarithmic model fits FPRL exactly: A = 1/(k(1-r1)), B = k/k2, a = 1-r1", "[fit][model]") {
  ReachingGains gains;  // k = 2, k2 = 6, r1 = 0.4
  const ReachingTimeCurve curve = exact_reaching_time_curve(LawKind::fprl, gains, log_grid(1e-3, 1e6, 46));
  CHECK_FALSE(curve.supremum.has_value());
  const ReachingTimeModelFit fit = fit_reaching_time_model(model_form_for(LawKind::fprl), curve.s0, curve.exact);
  REQUIRE(fit.usable);
  CHECK(fit.form == ReachingTimeModelForm::logarithmic);
  CHECK(fit.parameters[0].value == Approx(1.0 / (2.0 * 0.6)).epsilon(1e-7));
  CHECK(fit.parameters[1].value == Approx(2.0 / 6.0).epsilon(1e-7));
  CHECK(fit.parameters[2].value == Approx(0.6).epsilon(1e-7));
  CHECK(*fit.max_relative_residual < 1e-8);
}

TEST_CASE("paper gains: saturating fits of PDPRL and DPRL within 2 % on 1e-3..1e6", "[fit][model]") {
  ReachingGains gains;
  const std::vector<double> grid = log_grid(1e-3, 1e6, 91);
  for (LawKind law : {LawKind::pdprl, LawKind::dprl}) {
    CAPTURE(to_string(law));
    const ReachingTimeCurve curve = exact_reaching_time_curve(law, gains, grid);
    REQUIRE(curve.supremum.has_value());
    const ReachingTimeModelFit fit = fit_reaching_time_model(model_form_for(law), curve.s0, curve.exact);
    REQUIRE(fit.usable);
    CHECK(fit.parameters[0].name == "T_inf");
    CHECK(*fit.max_relative_residual < 0.02);
    // Its T_inf parameter is the exact supremum to within the fit's accuracy.
    CHECK(fit.parameters[0].value == Approx(*curve.supremum).epsilon(0.01));
    // Independent check of the reported residual: recompute at every grid point.
    double worst = 0.0;
    for (std::size_t i = 0; i < grid.size(); ++i)
      worst = std::max(worst, std::abs(*fit(grid[i]) / curve.exact[i] - 1.0));
    CHECK(worst == Approx(*fit.max_relative_residual).epsilon(1e-12));
    WARN(to_string(law) << " " << to_string(fit.form) << ": max rel. residual " << *fit.max_relative_residual
                        << ", T_inf " << fit.parameters[0].value << " +- " << fit.parameters[0].standard_error.value_or(-1)
                        << " (exact " << *curve.supremum << ")");
  }
}

TEST_CASE("robust (Cauchy) loss resists outliers the plain fit follows", "[fit][model]") {
  const std::vector<double> grid = log_grid(1e-3, 1e6, 61);
  const std::vector<double> truth = {0.5, 3.0, 0.6, 2.0};
  std::vector<double> t = synthetic(ReachingTimeModelForm::saturating, truth, grid, 1e-4, 3);
  for (std::size_t i = 5; i < t.size(); i += 12) t[i] *= 1.5;  // 5 gross outliers
  const ReachingTimeModelFit plain = fit_reaching_time_model(ReachingTimeModelForm::saturating, grid, t);
  ReachingTimeFitOptions options;
  options.robust = true;
  options.robust_scale = 0.01;
  const ReachingTimeModelFit robust = fit_reaching_time_model(ReachingTimeModelForm::saturating, grid, t, {}, options);
  REQUIRE(plain.usable);
  REQUIRE(robust.usable);
  const double plain_error = std::abs(plain.parameters[0].value / truth[0] - 1.0);
  const double robust_error = std::abs(robust.parameters[0].value / truth[0] - 1.0);
  CHECK(robust_error < 0.2 * plain_error);
  CHECK(robust_error < 1e-3);
}

TEST_CASE("non-finite or out-of-domain evaluations are invalid evaluations, never NaN", "[fit][model]") {
  CHECK_FALSE(evaluate_reaching_time_model(ReachingTimeModelForm::saturating, std::vector{0.5, -3.0, 0.6, 2.0}, 1.0));
  CHECK_FALSE(evaluate_reaching_time_model(ReachingTimeModelForm::two_stage,
                                           std::vector{0.4, 1.5, 2.0, 0.6, 1.5, 0.8, 2.5, 0.9}, 1.0));  // w > 1
  CHECK_FALSE(evaluate_reaching_time_model(ReachingTimeModelForm::logarithmic, std::vector{0.8, 0.3, 400.0}, 1e6));  // overflow
  CHECK_FALSE(evaluate_reaching_time_model(ReachingTimeModelForm::logarithmic, std::vector{0.8, 0.3, 0.6}, std::nan("")));

  const std::vector<double> grid = log_grid(1e-3, 1e6, 31);
  const std::vector<double> t = synthetic(ReachingTimeModelForm::logarithmic, {0.8, 0.3, 0.6}, grid, 0.0, 1);
  // Start outside the domain: Ceres cannot evaluate the first point; reported, not NaN.
  const ReachingTimeModelFit bad = fit_reaching_time_model(ReachingTimeModelForm::logarithmic, grid, t,
                                                           std::vector{0.8, -0.3, 0.6});
  CHECK_FALSE(bad.usable);
  CHECK(bad.invalid_evaluations > 0);
  CHECK_FALSE(bad.max_relative_residual.has_value());
  CHECK(all_finite(bad));
  CHECK_FALSE(bad(1.0).has_value());
  // Trial steps that leave the domain mid-fit (the paper PDPRL curve from the data's own
  // start does so) are rejected and counted; the fit still ends usable and finite.
  const ReachingTimeCurve curve = exact_reaching_time_curve(LawKind::pdprl, ReachingGains{}, grid);
  const ReachingTimeModelFit pdprl = fit_reaching_time_model(ReachingTimeModelForm::two_stage, curve.s0, curve.exact);
  CHECK(pdprl.usable);
  CHECK(pdprl.invalid_evaluations > 0);
  CHECK(all_finite(pdprl));

  CHECK_THROWS_WITH(fit_reaching_time_model(ReachingTimeModelForm::saturating, std::vector{1.0, 2.0, 3.0, 4.0},
                                            std::vector{0.1, 0.2, -0.3, 0.4}),
                    Catch::Contains("t: expected"));
  CHECK_THROWS_WITH(fit_reaching_time_model(ReachingTimeModelForm::saturating, std::vector{1.0, 2.0},
                                            std::vector{0.1, 0.2, 0.3}),
                    Catch::Contains("t: expected"));
}
