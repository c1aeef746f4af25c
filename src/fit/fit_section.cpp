#include "fit/fit_section.hpp"

#include <cmath>
#include <sstream>

#include "study/section_input.hpp"
#include "study/study_error.hpp"

namespace smctune {

namespace {

using section_input::where;
inline std::string text_of(const toml::node& node) { return section_input::node_text(node); }

[[noreturn]] void refuse(const std::string& at, const std::string& key, const std::string& rule, const std::string& got) {
  throw StudyError(at + ": key 'fit." + key + "': rule " + rule + ", got " + got);
}

struct Reader {
  const std::string& origin;
  const std::string& key;
  const toml::node& node;

  std::string at() const { return where(origin, node); }
  double real(bool (*ok)(double), const char* rule) const {
    double v;
    if (auto d = node.value_exact<double>()) v = *d;
    else if (auto i = node.value_exact<std::int64_t>()) v = static_cast<double>(*i);
    else refuse(at(), key, "expected a number", text_of(node));
    if (!std::isfinite(v) || !ok(v)) refuse(at(), key, rule, text_of(node));
    return v;
  }
  std::int64_t integer(std::int64_t min, std::int64_t max, const char* rule) const {
    const auto i = node.value_exact<std::int64_t>();
    if (!i) refuse(at(), key, "expected an integer", text_of(node));
    if (*i < min || *i > max) refuse(at(), key, rule, text_of(node));
    return *i;
  }
  bool boolean() const {
    const auto b = node.value_exact<bool>();
    if (!b) refuse(at(), key, "expected a boolean", text_of(node));
    return *b;
  }
  std::string text() const {
    const auto s = node.value_exact<std::string>();
    if (!s) refuse(at(), key, "expected a string", text_of(node));
    return *s;
  }
};

bool positive(double v) { return v > 0.0; }
bool open_unit(double v) { return v > 0.0 && v < 1.0; }

}  // namespace

FitSettings parse_fit_section(const toml::table* section, const std::string& origin) {
  FitSettings f;
  if (!section) return f;
  for (const auto& [k, node] : *section) {
    const std::string key(k.str());
    const Reader r{origin, key, node};
    if (key == "s0_min") f.s0_min = r.real(positive, "s0_min > 0");
    else if (key == "s0_max") f.s0_max = r.real(positive, "s0_max > 0");
    else if (key == "points") f.points = static_cast<std::size_t>(r.integer(8, 100000, "8 <= points <= 100000"));
    else if (key == "simulated_points")
      f.simulated_points = static_cast<std::size_t>(r.integer(2, 1000, "2 <= simulated_points <= 1000"));
    else if (key == "robust") f.model.robust = r.boolean();
    else if (key == "robust_scale") f.model.robust_scale = r.real(positive, "robust_scale > 0");
    else if (key == "surrogate_train")
      f.surrogate_train = static_cast<std::size_t>(r.integer(10, 1000000, "10 <= surrogate_train <= 1e6"));
    else if (key == "surrogate_holdout")
      f.surrogate_holdout = static_cast<std::size_t>(r.integer(10, 1000000, "10 <= surrogate_holdout <= 1e6"));
    else if (key == "surrogate_seed")
      f.surrogate_seed = static_cast<std::uint64_t>(r.integer(0, INT64_MAX, "surrogate_seed >= 0"));
    else if (key == "gain_min") f.ranges.gain_min = r.real(positive, "gain_min > 0");
    else if (key == "gain_max") f.ranges.gain_max = r.real(positive, "gain_max > 0");
    else if (key == "alpha1_min") f.ranges.alpha1_min = r.real(open_unit, "0 < alpha1_min < 1");
    else if (key == "alpha1_max") f.ranges.alpha1_max = r.real(open_unit, "0 < alpha1_max < 1");
    else if (key == "beta2_min") f.ranges.beta2_min = r.real(open_unit, "0 < beta2_min < 1");
    else if (key == "beta2_max") f.ranges.beta2_max = r.real(open_unit, "0 < beta2_max < 1");
    else if (key == "split_min") f.ranges.split_min = r.real(open_unit, "0 < split_min < 1");
    else if (key == "split_max") f.ranges.split_max = r.real(open_unit, "0 < split_max < 1");
    else if (key == "closed_loop") f.closed_loop = r.boolean();
    else if (key == "scenario_set") f.scenario_set = r.text();
    else
      refuse(r.at(), key,
             "unknown key in [fit] (known: s0_min, s0_max, points, simulated_points, robust, robust_scale, "
             "surrogate_train, surrogate_holdout, surrogate_seed, gain_min, gain_max, alpha1_min, alpha1_max, "
             "beta2_min, beta2_max, split_min, split_max, closed_loop, scenario_set)",
             text_of(node));
  }
  // Cross-key rules, reported at the section.
  const std::string at = where(origin, *section);
  if (!(f.s0_max > f.s0_min)) refuse(at, "s0_max", "s0_max > s0_min", std::to_string(f.s0_max));
  if (!(f.ranges.gain_max >= f.ranges.gain_min)) refuse(at, "gain_max", "gain_max >= gain_min", std::to_string(f.ranges.gain_max));
  if (!(f.ranges.alpha1_max >= f.ranges.alpha1_min))
    refuse(at, "alpha1_max", "alpha1_max >= alpha1_min", std::to_string(f.ranges.alpha1_max));
  if (!(f.ranges.beta2_max >= f.ranges.beta2_min))
    refuse(at, "beta2_max", "beta2_max >= beta2_min", std::to_string(f.ranges.beta2_max));
  if (!(f.ranges.split_max >= f.ranges.split_min))
    refuse(at, "split_max", "split_max >= split_min", std::to_string(f.ranges.split_max));
  return f;
}

void validate_fit_section(const toml::table& section, const std::string& origin) {
  (void)parse_fit_section(&section, origin);
}

}  // namespace smctune
