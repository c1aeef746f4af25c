// [validate] -> ValidateSettings (tune/validate_settings.hpp): types here, rules in Validate().
#include "study/section_input.hpp"
#include "study/sections.hpp"

#include <array>
#include <limits>

#include "sim/rig_settings.hpp"

namespace smctune {

using namespace section_input;

ValidateSettings parse_validate_section(const toml::table& section, const std::string& origin) {
  ValidateSettings out;
  for (const auto& entry : section) {
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const toml::node& node = entry.second;
    const std::string key(entry.first.str());
    const std::string path = "validate." + key;
    const auto pair = [&]() {
      const toml::array* a = node.as_array();
      if (!a || a->size() != 2) refuse(where(origin, node), path, "expected [lo, hi]", node_text(node));
      return std::array<double, 2>{require_number(*a->get(0), origin, path), require_number(*a->get(1), origin, path)};
    };
    if (key == "x1_deg") out.x1_deg = pair();
    else if (key == "m1_relative") out.m1_relative = require_number(node, origin, path);
    else if (key == "L_relative") out.L_relative = require_number(node, origin, path);
    else if (key == "sine_amplitude") out.sine_amplitude = pair();
    else if (key == "sine_omega") out.sine_omega = pair();
    else if (key == "sine_phase") out.sine_phase = pair();
    else if (key == "step_value") out.step_value = pair();
    else if (key == "step_time") out.step_time = require_number(node, origin, path);
    else if (key == "delay_samples") {
      const toml::array* a = node.as_array();
      if (!a || a->size() != 2) refuse(where(origin, node), path, "expected [lo, hi] (integers)", node_text(node));
      const auto lo = require_integer(*a->get(0), origin, path), hi = require_integer(*a->get(1), origin, path);
      if (lo < 0 || hi > max_delay_samples || lo > hi)
        refuse(where(origin, node), path, "0 <= lo <= hi <= " + std::to_string(max_delay_samples),
               "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      out.delay_samples = {static_cast<int>(lo), static_cast<int>(hi)};
    } else if (key == "samples" || key == "max_evaluations" || key == "seed") {
      const auto v = require_integer(node, origin, path);
      const std::int64_t hi = key == "seed" ? std::numeric_limits<std::int64_t>::max() : 1'000'000;
      if (v < (key == "samples" ? 1 : 0) || v > hi)
        refuse(where(origin, node), path, key == "samples" ? "1 <= samples <= 1000000" : key + " in [0, " + std::to_string(hi) + "]",
               node_text(node));
      if (key == "samples") out.samples = static_cast<int>(v);
      else if (key == "max_evaluations") out.max_evaluations = static_cast<int>(v);
      else out.seed = static_cast<std::uint64_t>(v);
    } else if (key == "run_after_tune") {
      const auto b = node.value_exact<bool>();
      if (!b) refuse(where(origin, node), path, "expected a boolean", node_text(node));
      out.run_after_tune = *b;
    } else {
      refuse(where(origin, node), path,
             "unknown key in [validate] (known: x1_deg, m1_relative, L_relative, sine_amplitude, sine_omega, "
             "sine_phase, step_value, step_time, delay_samples, samples, max_evaluations, seed, run_after_tune)",
             node_text(node));
    }
  }
  if (auto broken = out.Validate()) {
    const toml::node* at = section.get(broken->key);
    refuse(where(origin, at ? *at : static_cast<const toml::node&>(section)), "validate." + broken->key, broken->rule,
           broken->value);
  }
  return out;
}

}  // namespace smctune
