#include "fit/gain_surrogate.hpp"

#include "util/argument_error.hpp"

#include <ceres/ceres.h>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "fit/fixed_time_bound.hpp"
#include "sim/reaching_time.hpp"

namespace smctune {

namespace {

[[noreturn]] void refuse(const std::string& key, const std::string& expected, double got) {
  throw_invalid_argument(key, expected, got);
}

/// [0, 1) from the top 53 bits of one mt19937_64 draw (portable across standard libraries).
double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * unit_uniform(rng); }

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::exp(uniform(rng, std::log(lo), std::log(hi)));
}

/// Residual of one sample: (c . phi - t_inf) / t_inf. Relative, so that small and large
/// suprema weigh alike (T_inf spans two decades over the sample).
struct SurrogateResidual {
  std::array<double, 3> features;
  double t_inf;
  int* invalid;

  template <class T>
  bool operator()(const T* c, T* residual) const {
    using std::isfinite;
    residual[0] = (c[0] * features[0] + c[1] * features[1] + c[2] * features[2] - t_inf) / t_inf;
    if (!isfinite(residual[0])) {
      ++*invalid;
      return false;
    }
    return true;
  }
};

double dot(const std::array<double, 3>& c, const std::array<double, 3>& phi) {
  return c[0] * phi[0] + c[1] * phi[1] + c[2] * phi[2];
}

double r_squared(const std::array<double, 3>& c, const std::vector<GainSample>& samples, SurrogateStructure structure) {
  double mean = 0.0;
  for (const auto& s : samples) mean += s.t_inf;
  mean /= static_cast<double>(samples.size());
  double ss_res = 0.0, ss_tot = 0.0;
  for (const auto& s : samples) {
    const double e = dot(c, surrogate_features(s.gains, structure)) - s.t_inf;
    ss_res += e * e;
    ss_tot += (s.t_inf - mean) * (s.t_inf - mean);
  }
  return ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 0.0;
}

// The exact minimiser of sum ((c . phi_i - t_i) / t_i)^2 subject to c >= 0 (a linear
// least-squares problem with three non-negative unknowns): the least-squares solution on
// every support S of {0, 1, 2} (the other weights held at 0), the best one whose weights
// on S are all >= 0. The non-negative optimum is one of these, so the enumeration finds
// it; it is Ceres' start point, from which the bounded Levenberg-Marquardt only has to
// confirm it (it used to stall at the iteration limit with a weight pinned at its bound).
std::array<double, 3> nonnegative_least_squares(const std::vector<GainSample>& train, SurrogateStructure structure) {
  const Eigen::Index n = static_cast<Eigen::Index>(train.size());
  Eigen::MatrixXd a(n, 3);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto phi = surrogate_features(train[static_cast<std::size_t>(i)].gains, structure);
    for (int j = 0; j < 3; ++j) a(i, j) = phi[static_cast<std::size_t>(j)] / train[static_cast<std::size_t>(i)].t_inf;
  }
  std::array<double, 3> best = {0.0, 0.0, 0.0};
  double best_cost = b.squaredNorm();
  for (unsigned support = 1; support < 8; ++support) {
    std::vector<int> columns;
    for (int j = 0; j < 3; ++j)
      if (support & (1u << j)) columns.push_back(j);
    Eigen::MatrixXd sub(n, static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k) sub.col(static_cast<Eigen::Index>(k)) = a.col(columns[k]);
    const Eigen::VectorXd x = sub.colPivHouseholderQr().solve(b);
    if (!x.allFinite() || (x.array() < 0.0).any()) continue;
    const double cost = (sub * x - b).squaredNorm();
    if (cost < best_cost) {
      best_cost = cost;
      best = {0.0, 0.0, 0.0};
      for (std::size_t k = 0; k < columns.size(); ++k) best[static_cast<std::size_t>(columns[k])] = x(static_cast<Eigen::Index>(k));
    }
  }
  return best;
}

}  // namespace

Validation GainSamplingRanges::Validate() const {
  const auto range = [](const char* key_min, double lo, double hi, double floor, double ceiling) -> Validation {
    if (!(lo > floor) || !(hi < ceiling) || !(lo <= hi) || !std::isfinite(hi))
      return RuleViolation{key_min, "lo <= hi inside (" + std::to_string(floor) + ", " + std::to_string(ceiling) + ")",
                           number_text(lo)};
    return std::nullopt;
  };
  return first_violation(range("gain_min", gain_min, gain_max, 0.0, HUGE_VAL),
                         range("alpha1_min", alpha1_min, alpha1_max, 0.0, 1.0),
                         range("beta2_min", beta2_min, beta2_max, 0.0, 1.0),
                         range("split_min", split_min, split_max, 0.0, 1.0));
}

std::vector<ReachingGains> sample_admissible_gains(std::size_t n, std::uint64_t seed,
                                                   const GainSamplingRanges& ranges) {
  if (auto broken = ranges.Validate()) throw_invalid_argument(*broken);
  std::mt19937_64 rng(seed);
  std::vector<ReachingGains> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    ReachingGains g;
    g.k = log_uniform(rng, ranges.gain_min, ranges.gain_max);
    g.k1 = log_uniform(rng, ranges.gain_min, ranges.gain_max);
    g.k2 = log_uniform(rng, ranges.gain_min, ranges.gain_max);
    g.alpha1 = uniform(rng, ranges.alpha1_min, ranges.alpha1_max);
    g.alpha2 = 2.0 - g.alpha1;
    g.beta2 = uniform(rng, ranges.beta2_min, ranges.beta2_max);
    g.beta1 = 2.0 - g.beta2;
    const double total = g.k + g.k1 + g.k2;
    g.eps1 = uniform(rng, ranges.split_min, ranges.split_max) * total;
    g.eps2 = total - g.eps1;
    out.push_back(g);
  }
  return out;
}

std::string_view to_string(SurrogateStructure structure) {
  return structure == SurrogateStructure::printed_22 ? "printed_22" : "outer_exact";
}

std::array<double, 3> surrogate_features(const ReachingGains& g, SurrogateStructure structure) {
  std::array<double, 3> phi = {1.0 / (g.k2 * (g.alpha2 - 1.0)), 1.0 / (std::sqrt(g.eps1 * g.eps2) * (1.0 - g.beta2)),
                               1.0 / ((g.eps1 + g.eps2) * (1.0 - g.beta2))};
  if (structure == SurrogateStructure::outer_exact) {
    const std::optional<double> outer = outer_stage_time(make_piecewise_double_power_law(g));
    if (!outer) refuse("alpha1", "2 - alpha2 (the exact outer stage needs it)", g.alpha1);
    phi[0] = *outer;
  }
  for (double v : phi)
    if (!(v > 0.0) || !std::isfinite(v))
      refuse("gains", "admissible PDPRL gains (positive k, k1, k2, eps1, eps2; alpha2 > 1; beta2 < 1), term", v);
  return phi;
}

std::vector<GainSample> evaluate_gain_samples(const std::vector<ReachingGains>& gains,
                                              std::size_t* invalid_samples) {
  std::vector<GainSample> out;
  std::size_t invalid = 0;
  for (const auto& g : gains) {
    GainSample sample;
    sample.gains = g;
    const PiecewiseDoublePowerLaw law = make_piecewise_double_power_law(g);
    const FixedTimeBound bound = fixed_time_bound(law);  // throws on inadmissible gains
    const std::optional<double> sup = reaching_time_supremum(law);
    const bool finite = sup && std::isfinite(*sup) && *sup > 0.0 && std::isfinite(bound.corrected_22) &&
                        std::isfinite(bound.printed_22);
    if (!finite) {
      ++invalid;
      continue;
    }
    sample.t_inf = *sup;
    sample.corrected_22 = bound.corrected_22;
    sample.printed_22 = bound.printed_22;
    out.push_back(sample);
  }
  if (invalid_samples) *invalid_samples = invalid;
  return out;
}

BoundTightness bound_tightness(const std::vector<GainSample>& samples) {
  BoundTightness t;
  t.samples = samples.size();
  if (samples.empty()) return t;
  t.min_ratio = HUGE_VAL;
  for (const auto& s : samples) {
    const double ratio = s.corrected_22 / s.t_inf;
    if (s.corrected_22 < s.t_inf) ++t.violations;
    t.min_ratio = std::min(t.min_ratio, ratio);
    t.max_ratio = std::max(t.max_ratio, ratio);
    t.mean_ratio += ratio;
  }
  t.mean_ratio /= static_cast<double>(samples.size());
  return t;
}

SurrogateModel fit_surrogate(const std::vector<GainSample>& train, const std::vector<GainSample>& holdout,
                             SurrogateStructure structure) {
  if (train.size() < 3) refuse("train_samples", "at least 3", static_cast<double>(train.size()));
  if (holdout.empty()) refuse("holdout_samples", "at least 1", 0.0);
  SurrogateModel model;
  model.structure = structure;
  model.train_samples = train.size();
  model.holdout_samples = holdout.size();
  // Start at the exact non-negative least-squares solution (nonnegative_least_squares).
  std::array<double, 3> c = nonnegative_least_squares(train, structure);
  ceres::Problem problem;
  for (const auto& s : train) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SurrogateResidual, 1, 3>(
                                 new SurrogateResidual{surrogate_features(s.gains, structure), s.t_inf, &model.invalid_evaluations}),
                             nullptr, c.data());
  }
  // Each term is a (positive) stage time of (22): its weight cannot be negative. A weight
  // held at 0 by its bound says the term carries no information for these gains.
  for (int i = 0; i < 3; ++i) problem.SetParameterLowerBound(c.data(), i, 0.0);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  model.termination = summary.BriefReport();
  if (!summary.IsSolutionUsable() || !std::all_of(c.begin(), c.end(), [](double v) { return std::isfinite(v); })) {
    model.c = {0.0, 0.0, 0.0};  // never NaN; termination says why
    return model;
  }
  model.c = c;

  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(covariance_options);
  std::vector<std::pair<const double*, const double*>> blocks{{c.data(), c.data()}};
  if (train.size() > 3 && covariance.Compute(blocks, &problem)) {
    std::array<double, 9> cov{};
    if (covariance.GetCovarianceBlock(c.data(), c.data(), cov.data())) {
      const double sigma2 = 2.0 * summary.final_cost / static_cast<double>(train.size() - 3);
      for (std::size_t i = 0; i < 3; ++i) {
        const double var = cov[i * 3 + i] * sigma2;
        if (var >= 0.0 && std::isfinite(var)) model.c_standard_error[i] = std::sqrt(var);
      }
    }
  }
  model.r2_train = r_squared(c, train, structure);
  model.r2_holdout = r_squared(c, holdout, structure);
  for (const auto& s : holdout) {
    const double e = std::abs(dot(c, surrogate_features(s.gains, structure)) - s.t_inf);
    model.max_abs_error_holdout = std::max(model.max_abs_error_holdout, e);
    model.max_rel_error_holdout = std::max(model.max_rel_error_holdout, e / s.t_inf);
  }
  return model;
}

double surrogate_reach_time(const SurrogateModel& model, const ReachingGains& gains) {
  return dot(model.c, surrogate_features(gains, model.structure));
}

}  // namespace smctune
