#pragma once
// Gain-space surrogate of the PDPRL fixed-time supremum T_inf = sup_s0 T(s0):
// the structure of the corrected bound (22) with fitted weights,
//
//   T_inf ~ c1 / (k2 (alpha2 - 1)) + c2 / (sqrt(eps1 eps2) (1 - beta2)) + c3 / ((eps1 + eps2)(1 - beta2))
//
// with c >= 0 (each term is a stage time), fitted by Ceres (autodiff, bounds c_i >= 0) to exact
// T_inf (quadrature) on N seeded admissible gain sets, judged on a held-out sample.
// The corrected bound is the same expression with c = (1, pi/2, 1); c < that is the
// slack of the bound.
//
// Two structures (SurrogateStructure):
//  * printed_22: the three terms above, as specified. Its first term ignores k and k1,
//    which set most of the outer stage s0 -> 1 (k s and k1 s^alpha1 dominate k2 s^alpha2
//    near s = 1), so over a broad gain sample it explains T_inf only to R^2 ~ 0.8-0.9.
//  * outer_exact: the first term replaced by the exact outer stage Q(k, k1, k2)/(alpha2-1)
//    of fixed_time_bound.hpp (closed form under alpha1 + alpha2 = 2), the middle and inner
//    terms of (22) kept: R^2 > 0.99 on held-out gains. (With the exact middle and inner
//    stages too the sum is T_inf itself: closed_form_supremum, no fit needed.)
//
// Admissible sample (fixed-time condition on, continuity constraint by construction):
// k, k1, k2 log-uniform in [gain_min, gain_max]; alpha1 uniform in
// [alpha1_min, alpha1_max], alpha2 = 2 - alpha1; beta2 uniform in [beta2_min, beta2_max],
// beta1 = 2 - beta2; eps1 = f (k + k1 + k2) with f uniform in [split_min, split_max], and
// eps2 = k + k1 + k2 - eps1 (> 0 since f < 1). Random numbers: std::mt19937_64 mapped to
// [0, 1) by its top 53 bits (portable: no std::uniform_real_distribution), so a seed
// gives the same gain sets on every platform.
//
// Failure behaviour: bad ranges or sizes throw std::invalid_argument ("key: expected ...,
// got ..."); a sample whose exact T_inf or features are not finite is dropped and
// counted in invalid_samples; no reported number is NaN.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/reaching_gains.hpp"
#include "util/rule_violation.hpp"

namespace smctune {

struct GainSamplingRanges {
  double gain_min = 0.5, gain_max = 20.0;      // k, k1, k2 (log-uniform)
  double alpha1_min = 0.1, alpha1_max = 0.9;   // alpha1; alpha2 = 2 - alpha1
  double beta2_min = 0.1, beta2_max = 0.9;     // beta2; beta1 = 2 - beta2
  double split_min = 0.1, split_max = 0.9;     // eps1 / (k + k1 + k2)

  /// The first range that is not lo <= hi inside its open domain; sampling throws
  /// std::invalid_argument with it.
  Validation Validate() const;
};

/// n admissible PDPRL gain sets from `seed` (r, r1 left at their defaults).
std::vector<ReachingGains> sample_admissible_gains(std::size_t n, std::uint64_t seed,
                                                   const GainSamplingRanges& ranges = {});

enum class SurrogateStructure { printed_22, outer_exact };

std::string_view to_string(SurrogateStructure structure);

/// The three terms [s]: printed_22: 1/(k2(alpha2-1)), 1/(sqrt(eps1 eps2)(1-beta2)),
/// 1/((eps1+eps2)(1-beta2)); outer_exact: the first replaced by Q(k, k1, k2)/(alpha2-1).
/// Throws std::invalid_argument when a term is not positive and finite (inadmissible gains).
std::array<double, 3> surrogate_features(const ReachingGains& gains,
                                         SurrogateStructure structure = SurrogateStructure::printed_22);

/// A gain set with its exact supremum and the bounds of Section 2.1.2.
struct GainSample {
  ReachingGains gains;
  double t_inf = 0.0;         // exact sup_s0 T(s0) [s]
  double corrected_22 = 0.0;  // corrected bound [s]
  double printed_22 = 0.0;    // (22) as printed, |s0| >= 1 branch [s]
};

/// Exact T_inf and bounds for each gain set; invalid ones are dropped (counted).
std::vector<GainSample> evaluate_gain_samples(const std::vector<ReachingGains>& gains,
                                              std::size_t* invalid_samples = nullptr);

/// How the corrected bound compares with the exact supremum over a sample.
struct BoundTightness {
  std::size_t samples = 0;
  std::size_t violations = 0;  // corrected_22 < t_inf (must be 0: the bound holds)
  double min_ratio = 0.0;      // min corrected_22 / t_inf (>= 1)
  double mean_ratio = 0.0;
  double max_ratio = 0.0;
};

BoundTightness bound_tightness(const std::vector<GainSample>& samples);

struct SurrogateModel {
  SurrogateStructure structure = SurrogateStructure::printed_22;
  std::array<double, 3> c{};                             // fitted weights (dimensionless)
  std::array<std::optional<double>, 3> c_standard_error;  // ceres::Covariance x residual variance
  std::size_t train_samples = 0, holdout_samples = 0;
  std::size_t invalid_samples = 0;      // dropped (non-finite T_inf or features)
  int invalid_evaluations = 0;          // rejected residual evaluations during the fit
  double r2_train = 0.0, r2_holdout = 0.0;
  double max_abs_error_holdout = 0.0;   // [s]
  double max_rel_error_holdout = 0.0;
  std::string termination;              // Ceres BriefReport
};

/// Fits c on `train`, scores on `holdout` (both non-empty, train >= 3 samples).
SurrogateModel fit_surrogate(const std::vector<GainSample>& train, const std::vector<GainSample>& holdout,
                             SurrogateStructure structure = SurrogateStructure::printed_22);

/// c . surrogate_features(gains) [s]: the cheap T_inf for tuning (`reach_time_max`).
double surrogate_reach_time(const SurrogateModel& model, const ReachingGains& gains);

}  // namespace smctune
