#pragma once
// The gains a run folder's JSON holds (tuned.json "gains" and "baseline_gains", every
// front point's of pareto.json) checked by the rules of a study file before a report shows
// them or a verb simulates them.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace smctune {

/// The gains object `key` of a run's JSON (tuned.json "gains", "baseline_gains"): every
/// value a finite number obeying its parameter's rule of docs/parameters.md (the rules of
/// a study file: real_parameter_rule_violation), every name a controller parameter.
/// StudyError "<file>: key '<key>.<name>': rule <rule>, got <value>".
void check_gains_json(const nlohmann::json& gains, const std::string& key, const std::filesystem::path& file);

/// check_gains_json on every object member named "gains" anywhere in `document`
/// (pareto.json: each front point's and each law's paper gains), the key named by its
/// path ("runs[0].front[3].gains"). Iterative: the depth of `document` is bounded by
/// read_run_json, not trusted here.
void check_every_gains_json(const nlohmann::json& document, const std::filesystem::path& file);

}  // namespace smctune
