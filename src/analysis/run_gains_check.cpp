#include "analysis/run_gains_check.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "study/study.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// A refused value as the report prints numbers (6 significant digits).
std::string refused_number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

}  // namespace

void check_gains_json(const json& gains, const std::string& key, const fs::path& file) {
  if (!gains.is_object()) throw StudyError(file.string() + ": key '" + key + "': rule an object of gains, got " + gains.type_name());
  for (const auto& [name, value] : gains.items()) {
    const std::string at = file.string() + ": key '" + key + "." + name + "': rule ";
    if (!value.is_number()) throw StudyError(at + "a number, got " + value.type_name());
    const double v = value.get<double>();
    if (!std::isfinite(v)) throw StudyError(at + "a finite number, got " + refused_number(v));
    std::optional<std::string> broken;
    try {
      broken = real_parameter_rule_violation(name, v);
    } catch (const std::invalid_argument&) {
      throw StudyError(at + "a controller parameter (docs/parameters.md), got '" + name + "'");
    }
    if (broken) throw StudyError(at + *broken + ", got " + refused_number(v));
  }
}

void check_every_gains_json(const json& document, const fs::path& file) {
  std::vector<std::pair<const json*, std::string>> pending{{&document, ""}};
  while (!pending.empty()) {
    const auto [node, path] = pending.back();
    pending.pop_back();
    if (node->is_object()) {
      for (const auto& [key, value] : node->items()) {
        const std::string inner = path.empty() ? key : path + "." + key;
        if (key == "gains") check_gains_json(value, inner, file);
        else pending.emplace_back(&value, inner);
      }
    } else if (node->is_array()) {
      for (std::size_t i = 0; i < node->size(); ++i) pending.emplace_back(&(*node)[i], path + "[" + std::to_string(i) + "]");
    }
  }
}

}  // namespace smctune
