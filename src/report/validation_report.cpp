#include "report/validation_report.hpp"

#include <cstdio>

#include "report/report_text.hpp"

namespace smctune {
namespace {

using nlohmann::json;

json worst_json(const ValidationResult& r, const WorstCase& w) {
  json coordinates = json::object();
  for (std::size_t i = 0; i < r.box.size(); ++i) coordinates[r.box[i].name] = w.point.values[i];
  json objectives = json::object();
  const auto catalog = objective_catalog();
  for (std::size_t k = 0; k < objective_count; ++k) objectives[std::string(catalog[k].name)] = w.objectives[k];
  char stream[24];
  std::snprintf(stream, sizeof stream, "%016llx", static_cast<unsigned long long>(w.point.measurement_stream));
  return {{"coordinates", coordinates},
          {"measurement_stream", stream},
          {"status", to_string(w.status)},
          {"value", w.value},
          {"margin", w.margin},
          {"violated", w.margin < 0.0},
          {"found_at_evaluation", w.found_at},
          {"evaluations", w.evaluations},
          {"sample_violations", w.sample_violations},
          {"violation_probability",
           {{"estimate", w.violation_probability.estimate},
            {"lower95", w.violation_probability.lower},
            {"upper95", w.violation_probability.upper},
            {"method", "wilson"}}},
          {"objectives", objectives}};
}

}  // namespace

json validation_json(const ValidationResult& r) {
  json box = json::array();
  for (const BoxCoordinate& c : r.box)
    box.push_back({{"name", c.name}, {"unit", c.unit}, {"lower", c.lower}, {"upper", c.upper}, {"integer", c.integer},
                   {"searched", c.lower < c.upper}});
  json requirements = json::array();
  const auto catalog = objective_catalog();
  for (const RequirementValidation& q : r.requirements)
    requirements.push_back({{"requirement", q.limit.label()},
                            {"objective", catalog[q.limit.objective].name},
                            {"unit", catalog[q.limit.objective].unit},
                            {"aggregate", to_string(q.limit.aggregate)},
                            {"sense", to_string(q.limit.sense)},
                            {"limit", q.limit.limit},
                            {"bounds_every_scenario", q.bounds_every_scenario},
                            {"tuned", worst_json(r, q.tuned)},
                            {"baseline", worst_json(r, q.baseline)}});
  const ValidateSettings& s = r.settings;
  return {{"study", r.study},
          {"law", to_string(r.law)},
          {"samples", s.samples},
          {"max_evaluations", s.max_evaluations},
          {"seed", s.seed},
          {"step_time", s.step_time},
          {"box", box},
          {"searched_dimension", r.searched_dimension},
          {"requirements", requirements},
          {"tuned_violates", r.tuned_violates},
          {"baseline_violates", r.baseline_violates}};
}

std::string validation_markdown(const json& v) {
  std::string md = "## Worst cases (`smctune validate`)\n\n";
  const bool tuned_violates = v.at("tuned_violates").get<bool>(), baseline_violates = v.at("baseline_violates").get<bool>();
  md += std::string("**") +
        (tuned_violates ? "A worst case of the tuned gains breaks a per-scenario requirement."
                        : "No worst case found breaks a per-scenario (max) requirement of the tuned gains.") +
        "** Baseline: " + (baseline_violates ? "a worst case breaks one." : "none found.") + "\n\n";
  md += "Box searched (" + report_value(v.at("searched_dimension")) + " coordinates; " + report_value(v.at("samples")) +
        " Monte Carlo points, each with its own measurement-noise stream, then up to " +
        report_value(v.at("max_evaluations")) +
        " simulations of DIRECT-L + BOBYQA per requirement and gain set from the sample's worst):\n\n";
  std::vector<std::vector<std::string>> box;
  for (const json& c : v.at("box"))
    box.push_back({c.at("name").get<std::string>(), c.at("unit").get<std::string>(), report_value(c.at("lower")),
                   report_value(c.at("upper")), c.at("searched").get<bool>() ? "searched" : "fixed"});
  md += markdown_table({"coordinate", "unit", "lower", "upper", ""}, box) + "\n";
  md += "Each requirement applied to one scenario: margin = -(value - limit) / |limit| (>= 0 holds). A `max` requirement "
        "bounds every scenario, so a negative worst-case margin violates it; for a `mean` requirement one scenario above "
        "the limit is expected, and P(violation) over the box is the figure to read (Wilson 95 % interval).\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const json& q : v.at("requirements")) {
    for (const char* who : {"tuned", "baseline"}) {
      const json& w = q.at(who);
      std::string where;
      for (const auto& [name, value] : w.at("coordinates").items())
        where += (where.empty() ? "" : ", ") + name + " " + report_value(value);
      const json& p = w.at("violation_probability");
      rows.push_back({q.at("requirement").get<std::string>(), who, report_value(q.at("limit")), report_value(w.at("value")),
                      report_percent(w.at("margin").get<double>()), w.at("violated").get<bool>() ? "**yes**" : "no",
                      report_number(p.at("estimate").get<double>()) + " [" + report_number(p.at("lower95").get<double>()) +
                          ", " + report_number(p.at("upper95").get<double>()) + "]",
                      report_value(w.at("found_at_evaluation")) + " / " + report_value(w.at("evaluations")), where});
    }
  }
  md += markdown_table({"requirement", "gains", "limit", "worst value", "margin", "worst above limit", "P(violation) [95 %]",
                        "found at / evaluations", "worst scenario"},
                       rows) +
        "\n";
  return md;
}

std::string validation_summary_text(const ValidationResult& r) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "validate %s (%s): %d samples, <= %d search evaluations per requirement and gain set\n",
                r.study.c_str(), std::string(to_string(r.law)).c_str(), r.settings.samples, r.settings.max_evaluations);
  out += line;
  std::snprintf(line, sizeof line, "%-44s %-8s %11s %11s %8s %-20s %s\n", "requirement", "gains", "limit", "worst",
                "margin", "P(violation) 95%", "found at");
  out += line;
  for (const RequirementValidation& q : r.requirements)
    for (const auto& [who, w] : {std::pair<const char*, const WorstCase*>{"tuned", &q.tuned}, {"baseline", &q.baseline}}) {
      char p[64];
      std::snprintf(p, sizeof p, "%.3f [%.3f, %.3f]", w->violation_probability.estimate, w->violation_probability.lower,
                    w->violation_probability.upper);
      std::snprintf(line, sizeof line, "%-44s %-8s %11.5g %11.5g %+7.1f%% %-20s %zu/%zu%s\n", q.limit.label().c_str(), who,
                    q.limit.limit, w->value, 100.0 * w->margin, p, w->found_at, w->evaluations,
                    q.bounds_every_scenario && w->margin < 0.0 ? "  VIOLATED" : "");
      out += line;
    }
  out += r.tuned_violates ? "a worst case of the tuned gains violates a per-scenario requirement\n"
                          : "no worst case of the tuned gains violates a per-scenario requirement\n";
  return out;
}

}  // namespace smctune
