// [objective] -> ObjectiveSpec (evaluate/objective_spec.hpp describes the section).

#include <cmath>

#include "objectives/objective_catalog.hpp"
#include "study/section_input.hpp"
#include "study/sections.hpp"

namespace smctune {
namespace {

using namespace section_input;

double non_negative(const toml::node& v, const std::string& origin, const std::string& key) {
  const double x = require_number(v, origin, key);
  if (!(x >= 0.0) || !std::isfinite(x)) refuse(where(origin, v), key, "finite " + key.substr(key.rfind('.') + 1) + " >= 0", node_text(v));
  return x;
}

CostTerm parse_term(const std::string& name, const toml::node& v, const std::string& origin) {
  const std::string path = "objective.terms." + name;
  CostTerm term;
  const auto index = find_objective(name);
  if (!index) refuse(where(origin, v), path, known_objectives(), '"' + name + '"');
  term.objective = *index;
  if (number_of(v)) {
    term.weight = non_negative(v, origin, path);
    return term;
  }
  const auto* t = v.as_table();
  if (!t) refuse(where(origin, v), path, "a weight or {weight, aggregate, q | alpha, scale}", node_text(v));
  std::string aggregate = "mean";
  if (const auto* a = t->get("aggregate")) {
    aggregate = require_string(*a, origin, path + ".aggregate");
    if (aggregate == "mean") term.aggregate.kind = AggregateKind::mean;
    else if (aggregate == "max") term.aggregate.kind = AggregateKind::max;
    else if (aggregate == "percentile") term.aggregate = {AggregateKind::percentile, 90.0};
    else if (aggregate == "cvar") term.aggregate = {AggregateKind::cvar, 0.9};
    else refuse(where(origin, *a), path + ".aggregate", "one of {mean, max, percentile, cvar}", node_text(*a));
  }
  for (const auto& [k, x] : *t) {
    const std::string key(k.str());
    const std::string full = path + "." + key;
    if (key == "aggregate") continue;
    if (key == "weight") {
      term.weight = non_negative(x, origin, full);
    } else if (key == "q" && term.aggregate.kind == AggregateKind::percentile) {
      const double q = require_number(x, origin, full);
      if (!(q > 0.0 && q <= 100.0)) refuse(where(origin, x), full, "0 < q <= 100", node_text(x));
      term.aggregate.parameter = q;
    } else if (key == "alpha" && term.aggregate.kind == AggregateKind::cvar) {
      const double alpha = require_number(x, origin, full);
      if (!(alpha > 0.0 && alpha < 1.0)) refuse(where(origin, x), full, "0 < alpha < 1", node_text(x));
      term.aggregate.parameter = alpha;
    } else if (key == "scale") {
      if (x.is_string()) {
        if (*x.value<std::string>() != "baseline")
          refuse(where(origin, x), full, "a number > 0 or \"baseline\"", node_text(x));
        term.scale_is_baseline = true;
      } else {
        const double s = require_number(x, origin, full);
        if (!(s > 0.0) || !std::isfinite(s)) refuse(where(origin, x), full, "finite scale > 0", node_text(x));
        term.scale = s;
      }
    } else {
      refuse(where(origin, x), full,
             "known keys for aggregate \"" + aggregate + "\": weight, aggregate, scale" +
                 (aggregate == "percentile" ? ", q" : aggregate == "cvar" ? ", alpha" : ""),
             node_text(x));
    }
  }
  return term;
}

void parse_band(SettlingBand& band, const toml::node& v, const std::string& origin, const std::string& path) {
  const auto* t = v.as_table();
  if (!t) refuse(where(origin, v), path, "{relative = fraction, if_zero = width} or {absolute = width}", node_text(v));
  const auto positive = [&](const toml::node& x, const std::string& key) {
    const double w = require_number(x, origin, key);
    if (!(w > 0.0) || !std::isfinite(w)) refuse(where(origin, x), key, "finite width > 0", node_text(x));
    return w;
  };
  const auto* rel = t->get("relative");
  const auto* abs = t->get("absolute");
  if ((rel != nullptr) == (abs != nullptr))
    refuse(where(origin, v), path, "exactly one of relative, absolute", node_text(v));
  band.relative = rel != nullptr;
  band.width = positive(rel ? *rel : *abs, path + (rel ? ".relative" : ".absolute"));
  for (const auto& [k, x] : *t) {
    const std::string key(k.str());
    if (key == "relative" || key == "absolute") continue;
    if (key == "if_zero" && rel) band.if_zero = positive(x, path + ".if_zero");
    else refuse(where(origin, x), path + "." + key, "known keys: relative, if_zero, absolute", node_text(x));
  }
  if (!band.relative) band.if_zero = band.width;
}

void parse_metrics(MetricSettings& m, const toml::table& t, const std::string& origin) {
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    const std::string full = "objective.metrics." + key;
    // (node: an init-capture, as clang 14 cannot capture a structured binding)
    const auto positive = [&, &node = v] {
      const double x = require_number(node, origin, full);
      if (!(x > 0.0) || !std::isfinite(x)) refuse(where(origin, node), full, key + " > 0", node_text(node));
      return x;
    };
    if (key == "band_x1") parse_band(m.bands[0], v, origin, full);
    else if (key == "band_x2") parse_band(m.bands[1], v, origin, full);
    else if (key == "band_x3") parse_band(m.bands[2], v, origin, full);
    else if (key == "band_x4") parse_band(m.bands[3], v, origin, full);
    else if (key == "rise_from" || key == "rise_to") {
      const double x = require_number(v, origin, full);
      if (!(x > 0.0 && x < 1.0)) refuse(where(origin, v), full, "0 < " + key + " < 1", node_text(v));
      (key == "rise_from" ? m.rise_from : m.rise_to) = x;
    } else if (key == "reached_threshold") m.reached_threshold = positive();
    else if (key == "highpass_cutoff_hz") m.highpass_cutoff_hz = positive();
    else if (key == "steady_window") m.steady_window = positive();
    else
      refuse(where(origin, v), full,
             "known keys: band_x1, band_x2, band_x3, band_x4, rise_from, rise_to, reached_threshold, "
             "highpass_cutoff_hz, steady_window",
             node_text(v));
  }
  if (!(m.rise_to < m.rise_from))
    refuse(where(origin, t), "objective.metrics.rise_to", "rise_to < rise_from",
           number_text(m.rise_to) + " >= " + number_text(m.rise_from));
}

}  // namespace

ObjectiveSpec parse_objective_section(const toml::table& section, const std::string& origin) {
  ObjectiveSpec out;
  out.metrics_at = origin;
  const WeightedCost defaults = out.cost;
  out.cost.terms.clear();
  bool has_terms = false;
  for (const auto& [k, v] : section) {
    const std::string key(k.str());
    if (key == "failure_weight") {
      out.cost.failure_weight = non_negative(v, origin, "objective.failure_weight");
    } else if (key == "baseline_law") {
      const std::string law = require_string(v, origin, "objective.baseline_law");
      out.baseline_law = parse_law_kind(law);
      if (!out.baseline_law) refuse(where(origin, v), "objective.baseline_law", std::string(law_kind_rule), node_text(v));
    } else if (key == "terms") {
      const auto* t = v.as_table();
      if (!t) refuse(where(origin, v), "objective.terms", "expected a table of objective = weight | {...}", node_text(v));
      for (const auto& [name, term] : *t) out.cost.terms.push_back(parse_term(std::string(name.str()), term, origin));
      if (out.cost.terms.empty())
        refuse(where(origin, v), "objective.terms", "at least one term", "an empty table");
      has_terms = true;
    } else if (key == "metrics") {
      const auto* t = v.as_table();
      if (!t) refuse(where(origin, v), "objective.metrics", "expected a table", node_text(v));
      out.metrics_at = where(origin, v);
      parse_metrics(out.metrics, *t, origin);
    } else {
      refuse(where(origin, v), "objective." + key, "known keys: failure_weight, baseline_law, terms, metrics", node_text(v));
    }
  }
  if (!has_terms) out.cost.terms = defaults.terms;
  return out;
}

}  // namespace smctune
