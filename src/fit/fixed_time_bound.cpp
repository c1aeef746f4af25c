#include "fit/fixed_time_bound.hpp"

#include "util/argument_error.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace smctune {

namespace {

[[noreturn]] void refuse(const std::string& key, const std::string& expected, double got) {
  throw_invalid_argument(key, expected, got);
}

void require_s0(double s0) {
  if (!(s0 >= 0.0) || !std::isfinite(s0)) refuse("s0", "a finite number >= 0", s0);
}

}  // namespace

void require_fixed_time_pdprl(const PiecewiseDoublePowerLaw& law) {
  const auto positive = [](const char* key, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) refuse(key, "a positive finite gain", v);
  };
  positive("k", law.k);
  positive("k1", law.k1);
  positive("k2", law.k2);
  positive("eps1", law.eps1);
  positive("eps2", law.eps2);
  if (!(law.alpha1 > 0.0 && law.alpha1 < 1.0)) refuse("alpha1", "a number in (0, 1)", law.alpha1);
  if (!(law.alpha2 > 1.0) || !std::isfinite(law.alpha2)) refuse("alpha2", "a finite number > 1", law.alpha2);
  if (!(law.beta2 > 0.0 && law.beta2 < 1.0)) refuse("beta2", "a number in (0, 1)", law.beta2);
  if (!(std::abs(law.beta1 + law.beta2 - 2.0) <= 1e-9 * 2.0))
    refuse("beta1", "2 - beta2 (fixed-time condition, assumed by (16)-(17))", law.beta1);
}

double bound_term_15(const PiecewiseDoublePowerLaw& law, double s0) {
  require_s0(s0);
  if (s0 <= 1.0) return 0.0;
  const double e = 1.0 - law.alpha2;  // < 0
  return (std::log(law.k + law.k2) - std::log(law.k * std::pow(s0, e) + law.k2)) / (law.k * (law.alpha2 - 1.0));
}

double bound_term_17(const PiecewiseDoublePowerLaw& law, double s0) {
  require_s0(s0);
  const double s = std::min(s0, 1.0);
  const double inv_e = PiecewiseDoublePowerLaw::inv_e;
  if (s <= inv_e) return 0.0;
  const double ratio = std::sqrt(law.eps1 / law.eps2);
  const double e = 1.0 - law.beta2;
  return (std::atan(ratio * std::pow(s, e)) - std::atan(ratio * std::exp(-e))) /
         (std::sqrt(law.eps1 * law.eps2) * e);
}

double bound_term_19(const PiecewiseDoublePowerLaw& law, double s0) {
  require_s0(s0);
  const double s = std::min(s0, PiecewiseDoublePowerLaw::inv_e);
  const double e = 1.0 - law.beta2;
  return std::pow(s, e) / ((law.eps1 + law.eps2) * e);
}

double staged_bound(const PiecewiseDoublePowerLaw& law, double s0) {
  return bound_term_15(law, s0) + bound_term_17(law, s0) + bound_term_19(law, s0);
}

std::optional<double> outer_stage_time(const PiecewiseDoublePowerLaw& law) {
  if (!(std::abs(law.alpha1 + law.alpha2 - 2.0) <= 1e-9 * 2.0)) return std::nullopt;
  const double k = law.k, k1 = law.k1, k2 = law.k2;
  const double d = k * k - 4.0 * k1 * k2;
  const double b = 2.0 * k2 + k;
  double q;
  if (d < 0.0) {
    const double root = std::sqrt(-d);
    q = 2.0 / root * std::atan(root / b);  // = 2/root (pi/2 - atan(b/root)), b > 0
  } else if (d > 0.0) {
    const double root = std::sqrt(d);  // < b since k1 k2 > 0
    q = std::log((b + root) / (b - root)) / root;
  } else {
    q = 2.0 / b;
  }
  return q / (law.alpha2 - 1.0);
}

std::optional<double> closed_form_supremum(const PiecewiseDoublePowerLaw& law) {
  require_fixed_time_pdprl(law);
  const std::optional<double> outer = outer_stage_time(law);
  if (!outer) return std::nullopt;
  return *outer + bound_term_17(law, 1.0) + bound_term_19(law, PiecewiseDoublePowerLaw::inv_e);
}

FixedTimeBound fixed_time_bound(const PiecewiseDoublePowerLaw& law) {
  require_fixed_time_pdprl(law);
  const double pi = std::numbers::pi;
  const double a2 = law.alpha2 - 1.0;
  const double b2 = 1.0 - law.beta2;
  const double k4_inner = law.eps1 + law.eps2;
  const double root = std::sqrt(law.eps1 * law.eps2);
  FixedTimeBound b;
  b.t1_limit = std::log1p(law.k / law.k2) / (law.k * a2);
  b.t1_bound = 1.0 / (law.k2 * a2);
  b.t2_exact = bound_term_17(law, 1.0);
  b.t2_bound = pi / (2.0 * root * b2);
  b.t3_exact = bound_term_19(law, PiecewiseDoublePowerLaw::inv_e);
  b.t3_bound = 1.0 / (k4_inner * b2);
  b.printed_22 = b2 / k4_inner + a2 / law.k2 + pi / 2.0 * root * b2;
  b.printed_22_inner = 2.0 * b2 / k4_inner + pi / 2.0 * root * b2;
  b.corrected_22 = b.t1_bound + b.t2_bound + b.t3_bound;
  b.piecewise_exact = b.t1_limit + b.t2_exact + b.t3_exact;
  b.t1_exact = outer_stage_time(law);
  if (b.t1_exact) b.supremum = *b.t1_exact + b.t2_exact + b.t3_exact;
  return b;
}

}  // namespace smctune
