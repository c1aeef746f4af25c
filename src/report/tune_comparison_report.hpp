#pragma once
// The comparison of tuned and baseline gains (tune/tune_comparison.hpp) as tuned.json's
// "comparison" array, comparison.csv (docs/requirements.md "Outputs") and the table
// `smctune tune` prints.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tune/tune_comparison.hpp"

namespace smctune {

nlohmann::json comparison_json(const std::vector<SetChange>& sets);
std::string comparison_csv(const std::vector<SetChange>& sets);
std::string comparison_table(const std::vector<SetChange>& sets);

}  // namespace smctune
