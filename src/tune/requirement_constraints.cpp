#include "tune/requirement_constraints.hpp"

#include "objectives/objective_catalog.hpp"

namespace smctune {

std::vector<std::string> constraint_names(const std::vector<ResolvedLimit>& limits) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < limits.size(); ++i) {
    const ResolvedLimit& l = limits[i];
    names.push_back("g" + std::to_string(i) + "_" + std::string(objective_catalog()[l.objective].name) + "_" +
                    to_string(l.aggregate) + "_" + std::string(to_string(l.sense)));
  }
  return names;
}

std::vector<std::string> constraint_names(const RequirementsSpec& spec) {
  std::vector<std::string> names;
  for (const Requirement& r : spec.requirements)
    for (const auto* limit : {&r.max, &r.min})
      if (*limit)
        names.push_back("g" + std::to_string(names.size()) + "_" + r.objective + "_" + to_string(r.aggregate) + "_" +
                        (limit == &r.max ? "max" : "min"));
  return names;
}

std::vector<double> constraint_values(const std::vector<ResolvedLimit>& limits, const Evaluation& evaluation) {
  std::vector<double> g;
  for (const RequirementMargin& m : check_requirements(limits, evaluation).margins) g.push_back(m.g);
  return g;
}

nlohmann::json requirement_check_json(const RequirementCheck& check) {
  nlohmann::json rows = nlohmann::json::array();
  for (const RequirementMargin& m : check.margins) {
    const ResolvedLimit& l = m.limit;
    nlohmann::json written = l.written.relative_to_baseline
                                 ? nlohmann::json{{"baseline", l.written.value}}
                                 : nlohmann::json(l.written.value);
    rows.push_back({{"requirement", l.label()},
                    {"objective", objective_catalog()[l.objective].name},
                    {"unit", objective_catalog()[l.objective].unit},
                    {"aggregate", to_string(l.aggregate)},
                    {"sense", to_string(l.sense)},
                    {"limit_as_written", written},
                    {"limit", l.limit},
                    {"value", m.value},
                    {"g", m.g},
                    {"margin", -m.g},
                    {"holds", m.holds}});
  }
  return {{"feasible", check.feasible}, {"total_violation", check.total_violation}, {"limits", rows}};
}

}  // namespace smctune
