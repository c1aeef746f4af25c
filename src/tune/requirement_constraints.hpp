#pragma once
// The requirements of a study as the tuner's constraints (src/tune/tuner.hpp): the
// limits resolved on the tuning set (baseline limits against the baseline gains'
// evaluation there) become g_i <= 0, one per limit, scaled by the limit
// (src/evaluate/requirements.hpp). The same limits are re-resolved on the held-out set
// to report margins there.
#include <string>
#include <vector>

#include "evaluate/requirements.hpp"

namespace smctune {

/// Log-safe names of the constraints, "g<i>_<objective>_<aggregate>_<max|min>".
std::vector<std::string> constraint_names(const std::vector<ResolvedLimit>& limits);

/// The same names from the spec alone (before the limits are resolved).
std::vector<std::string> constraint_names(const RequirementsSpec& spec);

/// g_i of an evaluation, in limit order.
std::vector<double> constraint_values(const std::vector<ResolvedLimit>& limits, const Evaluation& evaluation);

}  // namespace smctune
