#pragma once
// A broken input rule as a settings struct's Validate() reports it: the key (dotted path
// inside its section, e.g. "free.k.lower"), the rule in words ("lower < upper") and the
// offending value as written. study/ adds file:line:column (or names the --set) when it
// turns this into a StudyError.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "util/number_text.hpp"

namespace smctune {

struct RuleViolation {
  std::string key;
  std::string rule;
  std::string value;
};

using Validation = std::optional<RuleViolation>;

// The rules of a single value as every Validate() words them: the one place their text
// is written ("k > 0", "0 < alpha1 < 1", ...), so that a study file's refusal, a --set's
// and a library caller's read the same. Each returns nothing when `v` obeys the rule; a
// NaN breaks every rule. Bounds are printed as %g prints them (6 significant digits), the
// value with 17 (util/number_text.hpp).

/// key > 0 (+inf passes: an actuator limit's "none").
inline Validation rule_positive(std::string_view key, double v) {
  if (v > 0.0) return std::nullopt;
  return RuleViolation{std::string(key), std::string(key) + " > 0", number_text(v)};
}

/// key >= 0.
inline Validation rule_at_least_zero(std::string_view key, double v) {
  if (v >= 0.0) return std::nullopt;
  return RuleViolation{std::string(key), std::string(key) + " >= 0", number_text(v)};
}

/// key finite.
inline Validation rule_finite(std::string_view key, double v) {
  if (std::isfinite(v)) return std::nullopt;
  return RuleViolation{std::string(key), std::string(key) + " finite", number_text(v)};
}

/// key finite and > 0 (one rule for a value where inf means nothing: inf is refused by
/// "finite", a finite value by "> 0").
inline Validation rule_finite_positive(std::string_view key, double v) {
  if (!std::isfinite(v)) return rule_finite(key, v);
  return rule_positive(key, v);
}

/// key finite and >= 0 (likewise).
inline Validation rule_finite_at_least_zero(std::string_view key, double v) {
  if (!std::isfinite(v)) return rule_finite(key, v);
  return rule_at_least_zero(key, v);
}

/// lo < key < hi.
inline Validation rule_between(std::string_view key, double v, double lo, double hi) {
  if (v > lo && v < hi) return std::nullopt;
  return RuleViolation{std::string(key), number_text(lo, "%g") + " < " + std::string(key) + " < " + number_text(hi, "%g"),
                       number_text(v)};
}

/// key > lo.
inline Validation rule_greater_than(std::string_view key, double v, double lo) {
  if (v > lo) return std::nullopt;
  return RuleViolation{std::string(key), std::string(key) + " > " + number_text(lo, "%g"), number_text(v)};
}

/// lo <= key <= hi, integers.
inline Validation rule_integer_between(std::string_view key, std::int64_t v, std::int64_t lo, std::int64_t hi) {
  if (v >= lo && v <= hi) return std::nullopt;
  return RuleViolation{std::string(key), std::to_string(lo) + " <= " + std::string(key) + " <= " + std::to_string(hi),
                       std::to_string(v)};
}

/// key >= lo, integers.
inline Validation rule_integer_at_least(std::string_view key, std::int64_t v, std::int64_t lo) {
  if (v >= lo) return std::nullopt;
  return RuleViolation{std::string(key), std::string(key) + " >= " + std::to_string(lo), std::to_string(v)};
}

/// The first broken rule of `checks`, in order.
template <class... Checks>
Validation first_violation(const Checks&... checks) {
  Validation found;
  ((found = found ? found : checks), ...);
  return found;
}

}  // namespace smctune
