#include "tune/reach_time_constraint.hpp"

#include <cmath>
#include <limits>

#include "sim/reaching_time.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

constexpr std::size_t kSurrogateTrain = 300;
constexpr std::size_t kSurrogateHoldout = 200;
constexpr double kUncomputablePenaltyFactor = 1e3;

double exact_supremum(LawKind law, const ReachingGains& gains) {
  try {
    const auto sup = reaching_time_supremum(law, gains);
    return sup && std::isfinite(*sup) ? *sup : std::numeric_limits<double>::infinity();
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
}

}  // namespace

std::optional<ReachTimeConstraint> ReachTimeConstraint::from_settings(const TuneSettings& settings, bool fixed_time,
                                                                      std::uint64_t seed) {
  if (!settings.reach_time_max) return std::nullopt;
  ReachTimeConstraint c;
  c.law_ = settings.law;
  c.max_ = *settings.reach_time_max;
  c.weight_ = settings.reach_time_penalty;
  if (settings.reach_time_model == "surrogate") {
    if (!fixed_time)
      throw StudyError(settings.at + ": key 'tune.reach_time_model': rule the surrogate needs the fixed-time "
                                     "condition (fixed_time = true), got \"surrogate\" without it");
    const auto train = evaluate_gain_samples(sample_admissible_gains(kSurrogateTrain, seed));
    const auto holdout = evaluate_gain_samples(sample_admissible_gains(kSurrogateHoldout, seed + 1));
    c.surrogate_ = fit_surrogate(train, holdout, SurrogateStructure::outer_exact);
  }
  return c;
}

double ReachTimeConstraint::reach_time(const ReachingGains& gains) const {
  if (!surrogate_) return exact_supremum(law_, gains);
  try {
    const double t = surrogate_reach_time(*surrogate_, gains);
    return std::isfinite(t) ? t : std::numeric_limits<double>::infinity();
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
}

double ReachTimeConstraint::penalty(const ReachingGains& gains) const {
  const double t = reach_time(gains);
  if (!std::isfinite(t)) return weight_ * kUncomputablePenaltyFactor;
  return weight_ * std::max(0.0, t / max_ - 1.0);
}

ReachTimeCheck ReachTimeConstraint::check(const ReachingGains& gains) const {
  ReachTimeCheck c;
  c.surrogate = surrogate_.has_value();
  c.reach_time_max = max_;
  c.reach_time = reach_time(gains);
  c.penalty = penalty(gains);
  c.exact_reach_time = exact_supremum(law_, gains);
  c.model = surrogate_;
  return c;
}

}  // namespace smctune
