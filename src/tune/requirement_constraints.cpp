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

}  // namespace smctune
