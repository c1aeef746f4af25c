#pragma once
// Reaching time of the 1-D reaching dynamics s' = -R(s) (Section 2.1.2, Fig. 4 of the
// paper), for any ReachingLaw (FPRL (35), DPRL (36), PDPRL (13)/(37)).
//
//   T(s0) = int_0^|s0| ds / R(s)   [s]          (R odd, R(s) > 0 for s > 0)
//
// Two independent computations:
//  * reaching_time_quadrature: Boost.Math adaptive quadrature, split at the law's
//    breakpoints and at |s| = 1 so that every piece is smooth. The piece touching 0
//    carries the integrable singularity 1/R ~ s^-beta / C (beta = small_s_exponent()
//    < 1): tanh_sinh, which clusters nodes at the end points. Pieces in [1, inf) are
//    integrated in y = ln s (ds = e^y dy), where the far field of every law is smooth
//    and at most exponentially decaying, with adaptive Gauss-Kronrod. Target: 1e-10
//    relative (checked against closed forms in tests/sim/reaching_time_test.cpp).
//  * reaching_time_simulated: s' = -R(s) integrated with the project's rk4_step and a
//    step proportional to the local time scale |s|/R(|s|) (so the stiff far field of
//    DPRL at s0 = 1e6 and the finite-time collapse at 0 are both resolved).
// reaching_time_supremum: sup_s0 T(s0) = int_0^inf ds/R (exp_sinh on [1, inf)); nullopt
// when the law is not fixed-time (FPRL: T grows like ln(s0)/k).
//
// Sign convention: s0 may be negative; T depends on |s0| only (R is odd).
// Failure behaviour: non-finite s0, a law whose small-s exponent is >= 1 (T infinite),
// or R(s) <= 0 / non-finite for some s > 0 throw std::invalid_argument with
// "key: expected ..., got ...". No function here returns NaN.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include "control/reaching_gains.hpp"
#include "control/reaching_law.hpp"
#include "sim/rk4.hpp"
#include "util/argument_error.hpp"

namespace smctune {

/// Relative tolerance asked of every Boost quadrature call below.
inline constexpr double reaching_time_tolerance = 1e-12;

/// Controls of reaching_time_simulated.
struct ReachingSimulationOptions {
  double eta = 1e-3;           // step / local time scale |s|/R(|s|), dimensionless
  double h_max = 1e-2;         // largest step [s]
  double threshold = 1e-12;    // stop once |s| < threshold (absolute, units of s);
                               // the time left, ~threshold^(1-beta)/(C(1-beta)), is ~1e-8 s
                               // for the paper's gains and is not added
  std::size_t max_steps = 20'000'000;  // guard; exceeding it throws std::runtime_error

  /// The first control out of range (eta in (0, 0.1], h_max and threshold positive and
  /// finite, max_steps >= 1); the solvers throw std::invalid_argument with it.
  Validation Validate() const;
};

namespace reaching_time_detail {

[[noreturn]] void throw_invalid(const std::string& key, const std::string& expected, double got);

inline void require_finite_s0(double s0) {
  if (!std::isfinite(s0)) throw_invalid("s0", "a finite number", s0);
}

template <ReachingLaw L>
void require_finite_time(const L& law) {
  const double beta = law.small_s_exponent();
  if (!(beta < 1.0)) throw_invalid("law", "small-s exponent < 1 (finite-time reaching)", beta);
}

/// 1/R(s) for s > 0, checked: R must be positive and finite there.
template <ReachingLaw L>
double inverse_rate(const L& law, double s) {
  const double rate = law.rate(s);
  if (!(rate > 0.0) || !std::isfinite(rate)) {
    std::ostringstream key;
    key.precision(17);
    key << "law: R(" << s << ")";
    throw_invalid(key.str(), "a positive finite rate", rate);
  }
  return 1.0 / rate;
}

/// e^y / R(e^y): the integrand of T in y = ln s. 0 where e^y overflows (its limit for a
/// law whose far field grows at least linearly, as all three do).
template <ReachingLaw L>
double inverse_rate_log(const L& law, double y) {
  const double s = std::exp(y);
  if (!std::isfinite(s)) return 0.0;
  const double rate = law.rate(s);
  if (std::isinf(rate)) return 0.0;
  return s * inverse_rate(law, s);
}

/// The cut points 0 < c1 < ... < upper of [0, upper]: the law's breakpoints and 1.
template <ReachingLaw L>
std::vector<double> cut_points(const L& law, double upper) {
  std::vector<double> cuts;
  for (double b : law.breakpoints())
    if (b > 0.0 && b < upper) cuts.push_back(b);
  if (1.0 < upper) cuts.push_back(1.0);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  cuts.push_back(upper);
  return cuts;
}

/// int_lo^hi ds/R(s) for 0 < lo < hi on a piece where R is smooth.
template <ReachingLaw L>
double smooth_piece(const L& law, double lo, double hi) {
  using boost::math::quadrature::gauss_kronrod;
  if (lo >= 1.0) {
    auto f = [&law](double y) { return inverse_rate_log(law, y); };
    return gauss_kronrod<double, 31>::integrate(f, std::log(lo), std::log(hi), 20,
                                                reaching_time_tolerance);
  }
  auto f = [&law](double s) { return inverse_rate(law, s); };
  return gauss_kronrod<double, 31>::integrate(f, lo, hi, 20, reaching_time_tolerance);
}

/// int_0^hi ds/R(s): the piece with the integrable singularity at 0 (tanh_sinh).
template <ReachingLaw L>
double singular_piece(const L& law, double hi) {
  boost::math::quadrature::tanh_sinh<double> integrator;
  auto f = [&law](double s) { return inverse_rate(law, s); };
  return integrator.integrate(f, 0.0, hi, reaching_time_tolerance);
}

}  // namespace reaching_time_detail

/// T(s0) = int_0^|s0| ds/R(s) [s] by adaptive quadrature (see the file comment).
template <ReachingLaw L>
double reaching_time_quadrature(const L& law, double s0) {
  using namespace reaching_time_detail;
  require_finite_s0(s0);
  require_finite_time(law);
  const double upper = std::abs(s0);
  if (upper == 0.0) return 0.0;
  const std::vector<double> cuts = cut_points(law, upper);
  double total = singular_piece(law, cuts.front());
  for (std::size_t i = 1; i < cuts.size(); ++i) total += smooth_piece(law, cuts[i - 1], cuts[i]);
  return total;
}

/// sup_s0 T(s0) = int_0^inf ds/R(s) [s], or nullopt when the law is not fixed-time
/// (has_finite_supremum false: the integral diverges).
template <ReachingLaw L>
std::optional<double> reaching_time_supremum(const L& law) {
  using namespace reaching_time_detail;
  require_finite_time(law);
  if (!has_finite_supremum(law)) return std::nullopt;
  double start = 1.0;
  for (double b : law.breakpoints()) start = std::max(start, b);
  const double head = reaching_time_quadrature(law, start);
  boost::math::quadrature::exp_sinh<double> integrator;
  auto f = [&law](double s) {
    if (!std::isfinite(s)) return 0.0;
    const double rate = law.rate(s);
    return std::isinf(rate) ? 0.0 : inverse_rate(law, s);
  };
  const double tail =
      integrator.integrate(f, start, std::numeric_limits<double>::infinity(), reaching_time_tolerance);
  return head + tail;
}

/// Outcome of integrating s' = -R(s) from s0 until |s| < threshold.
struct ReachingSimulation {
  double time = 0.0;        // reaching time [s] (crossing interpolated if s changed sign)
  std::size_t steps = 0;    // accepted RK4 steps
  double final_s = 0.0;     // |s| where the run stopped
};

/// Integrates s' = -R(s) with rk4_step and h = min(h_max, eta |s|/R(|s|)). A step that
/// would jump over one of the law's breakpoints is shortened (down to 1e-4 of its size)
/// so the discontinuity of R (PDPRL at 1/e) costs O(h) only on a tiny step. A sign
/// change of s ends the run with the crossing time linearly interpolated.
/// Throws std::invalid_argument on bad input, std::runtime_error past max_steps.
template <ReachingLaw L>
ReachingSimulation simulate_reaching(const L& law, double s0, const ReachingSimulationOptions& options = {}) {
  using namespace reaching_time_detail;
  require_finite_s0(s0);
  if (auto broken = options.Validate()) throw_invalid_argument(*broken);
  ReachingSimulation out;
  // Work with |s| (R odd): the dynamics of s0 < 0 mirror those of |s0|.
  double s = std::abs(s0);
  const auto rhs = [&law](double, const std::array<double, 1>& y) {
    return std::array<double, 1>{-law.rate(y[0])};
  };
  const auto crosses_breakpoint = [&law](double from, double to) {
    for (double b : law.breakpoints())
      if ((from >= b && to < b) || (from < b && to >= b)) return true;
    return false;
  };
  while (s >= options.threshold) {
    if (out.steps >= options.max_steps)
      throw std::runtime_error("simulate_reaching: max_steps exceeded before |s| < threshold");
    const double time_scale = s * inverse_rate(law, s);
    const double h_full = std::min(options.h_max, options.eta * time_scale);
    double h = h_full;
    double next = rk4_step<1>(rhs, out.time, {s}, h)[0];
    while (next > 0.0 && crosses_breakpoint(s, next) && h > 1e-4 * h_full) {
      h *= 0.1;
      next = rk4_step<1>(rhs, out.time, {s}, h)[0];
    }
    ++out.steps;
    if (!std::isfinite(next)) throw_invalid("law: rk4 step from s", "a finite next state", s);
    if (next <= 0.0) {  // crossed (or hit) 0 inside this step
      out.time += h * s / (s - next);
      s = 0.0;
      break;
    }
    out.time += h;
    s = next;
  }
  out.final_s = s;
  return out;
}

/// T(s0) [s] from simulate_reaching.
template <ReachingLaw L>
double reaching_time_simulated(const L& law, double s0, const ReachingSimulationOptions& options = {}) {
  return simulate_reaching(law, s0, options).time;
}

// ---- Type-erased edge for the CLI and study files (LawKind + ReachingGains). ----

double reaching_time_quadrature(LawKind kind, const ReachingGains& gains, double s0);
std::optional<double> reaching_time_supremum(LawKind kind, const ReachingGains& gains);
double reaching_time_simulated(LawKind kind, const ReachingGains& gains, double s0,
                               const ReachingSimulationOptions& options = {});

/// The `smctune reach` record: {"law","s0","exact","simulated","sup"}.
struct ReachingTimeReport {
  LawKind law = LawKind::pdprl;
  double s0 = 0.0;                // initial sliding variable
  double exact = 0.0;             // quadrature T(s0) [s]
  double simulated = 0.0;         // rk4 T(s0) [s]
  std::optional<double> sup;      // sup T [s]; nullopt when not fixed-time
};

ReachingTimeReport reaching_time_report(LawKind kind, const ReachingGains& gains, double s0,
                                        const ReachingSimulationOptions& options = {});

}  // namespace smctune
