// [fit] -> FitSettings (fit/fit_settings.hpp): types here, rules in Validate().
#include <cstdint>

#include "study/section_input.hpp"
#include "study/sections.hpp"

namespace smctune {

using namespace section_input;

FitSettings parse_fit_section(const toml::table& section, const std::string& origin) {
  FitSettings f;
  for (const auto& [k, node] : section) {
    const std::string key(k.str());
    const std::string full = "fit." + key;
    const auto real = [&] { return require_number(node, origin, full); };
    const auto count = [&] {
      const std::int64_t i = require_integer(node, origin, full);
      if (i < 0) refuse(where(origin, node), full, key + " >= 0", node_text(node));
      return static_cast<std::size_t>(i);
    };
    const auto boolean = [&] {
      if (auto b = node.value_exact<bool>()) return *b;
      refuse(where(origin, node), full, "expected a boolean", node_text(node));
    };
    if (key == "s0_min") f.s0_min = real();
    else if (key == "s0_max") f.s0_max = real();
    else if (key == "points") f.points = count();
    else if (key == "simulated_points") f.simulated_points = count();
    else if (key == "robust") f.model.robust = boolean();
    else if (key == "robust_scale") f.model.robust_scale = real();
    else if (key == "surrogate_train") f.surrogate_train = count();
    else if (key == "surrogate_holdout") f.surrogate_holdout = count();
    else if (key == "surrogate_seed") {
      const std::int64_t seed = require_integer(node, origin, full);
      if (seed < 0) refuse(where(origin, node), full, "surrogate_seed >= 0", node_text(node));
      f.surrogate_seed = static_cast<std::uint64_t>(seed);
    } else if (key == "gain_min") f.ranges.gain_min = real();
    else if (key == "gain_max") f.ranges.gain_max = real();
    else if (key == "alpha1_min") f.ranges.alpha1_min = real();
    else if (key == "alpha1_max") f.ranges.alpha1_max = real();
    else if (key == "beta2_min") f.ranges.beta2_min = real();
    else if (key == "beta2_max") f.ranges.beta2_max = real();
    else if (key == "split_min") f.ranges.split_min = real();
    else if (key == "split_max") f.ranges.split_max = real();
    else if (key == "closed_loop") f.closed_loop = boolean();
    else if (key == "scenario_set") f.scenario_set = require_string(node, origin, full);
    else
      refuse(where(origin, node), full,
             "unknown key in [fit] (known: s0_min, s0_max, points, simulated_points, robust, robust_scale, "
             "surrogate_train, surrogate_holdout, surrogate_seed, gain_min, gain_max, alpha1_min, alpha1_max, "
             "beta2_min, beta2_max, split_min, split_max, closed_loop, scenario_set)",
             node_text(node));
  }
  refuse_violation(f.Validate(), section, origin, "fit.");
  return f;
}

}  // namespace smctune
