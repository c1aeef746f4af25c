#include "tune/tune_comparison.hpp"

#include <cmath>
#include <cstdio>

#include "objectives/objective_catalog.hpp"

namespace smctune {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string short_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string ts_text(const Evaluation& e) {
  return e.Ts_min == e.Ts_max ? short_number(e.Ts_min) : short_number(e.Ts_min) + ".." + short_number(e.Ts_max);
}

nlohmann::json ts_json(const Evaluation& e) {
  return e.Ts_min == e.Ts_max ? nlohmann::json(e.Ts_min) : nlohmann::json::array({e.Ts_min, e.Ts_max});
}

// -1: a worse than b, 0: equal, +1: a better, for the given direction.
int compare(double tuned, double baseline, bool lower_is_better) {
  if (tuned == baseline) return 0;
  return (tuned < baseline) == lower_is_better ? 1 : -1;
}

}  // namespace

double directed_improvement(double baseline, double tuned, bool lower_is_better) {
  const double sign = lower_is_better ? 1.0 : -1.0;
  if (baseline == 0.0) return tuned == 0.0 ? 0.0 : (sign * tuned > 0.0 ? -1.0 : 1.0);
  return sign * (baseline - tuned) / std::abs(baseline);
}

ComparisonOutputs compare_with_baseline(const TuneStudyResult& result) {
  struct Set {
    std::string set, role;
    const Evaluation* baseline;
    const Evaluation* tuned;
    const RequirementCheck& baseline_check;
    const RequirementCheck& tuned_check;
  };
  std::vector<Set> sets;
  for (const SetComparison* c : {&result.tuning, result.heldout ? &*result.heldout : nullptr,
                                 result.heldout_ideal ? &*result.heldout_ideal : nullptr})
    if (c) sets.push_back({c->evaluator->scenario_set().name, c->role, &c->baseline, &c->tuned, c->baseline_check, c->tuned_check});
  ComparisonOutputs out;
  out.json = nlohmann::json::array();
  out.csv = "set,role,kind,metric,aggregate,direction,unit,Ts,baseline,tuned,limit,relative_improvement,"
            "baseline_margin,tuned_margin,tuned_holds\n";
  const auto catalog = objective_catalog();
  char line[512];

  // Objectives: one row per objective, one column group per set.
  out.table += "change = relative improvement of the tuned over the baseline gains, (baseline - tuned) / |baseline| "
               "for lower-is-better objectives (> 0: tuned better)\n";
  std::snprintf(line, sizeof line, "%-27s %-6s %-9s", "objective (mean over set)", "better", "unit");
  out.table += line;
  for (const Set& s : sets) {
    std::snprintf(line, sizeof line, " | %-9.9s %11s %11s %8s", s.set.c_str(), "baseline", "tuned", "change");
    out.table += line;
  }
  out.table += "\n";
  for (std::size_t k = 0; k < objective_count; ++k) {
    const ObjectiveInfo& o = catalog[k];
    const bool lower = o.direction == Direction::lower_is_better;
    std::string unit(o.unit);
    if (o.depends_on_Ts && !sets.empty()) unit += " @Ts=" + ts_text(*sets.front().tuned);
    std::snprintf(line, sizeof line, "%-27s %-6s %-9s", std::string(o.name).c_str(),
                  std::string(to_string(o.direction)).c_str(), unit.c_str());
    out.table += line;
    for (const Set& s : sets) {
      const double b = s.baseline->aggregated[k].mean, t = s.tuned->aggregated[k].mean;
      const double r = directed_improvement(b, t, lower);
      std::snprintf(line, sizeof line, " | %-9s %11.5g %11.5g %+7.1f%%", "", b, t, 100.0 * r);
      out.table += line;
    }
    out.table += "\n";
  }
  for (const char* row : {"cost", "failures"}) {
    std::snprintf(line, sizeof line, "%-27s %-6s %-9s", row, "lower", row[0] == 'c' ? "1" : "runs");
    out.table += line;
    for (const Set& s : sets) {
      const double b = row[0] == 'c' ? s.baseline->cost : static_cast<double>(s.baseline->failures);
      const double t = row[0] == 'c' ? s.tuned->cost : static_cast<double>(s.tuned->failures);
      std::snprintf(line, sizeof line, " | %-9s %11.5g %11.5g %+7.1f%%", "", b, t, 100.0 * directed_improvement(b, t, true));
      out.table += line;
    }
    out.table += "\n";
  }

  for (const Set& s : sets) {
    nlohmann::json objectives = nlohmann::json::array();
    std::vector<std::string> worse;
    int better = 0;
    const std::string Ts = number(s.tuned->Ts_min) + (s.tuned->Ts_min == s.tuned->Ts_max ? "" : ".." + number(s.tuned->Ts_max));
    for (std::size_t k = 0; k < objective_count; ++k) {
      const ObjectiveInfo& o = catalog[k];
      const bool lower = o.direction == Direction::lower_is_better;
      const double b = s.baseline->aggregated[k].mean, t = s.tuned->aggregated[k].mean;
      const double r = directed_improvement(b, t, lower);
      const int c = compare(t, b, lower);
      if (c < 0) worse.push_back(std::string(o.name));
      if (c > 0) ++better;
      nlohmann::json row = {{"objective", o.name}, {"aggregate", "mean"}, {"direction", to_string(o.direction)},
                            {"unit", o.unit},      {"baseline", b},       {"tuned", t},
                            {"relative_improvement", r}};
      if (o.depends_on_Ts) row["Ts"] = ts_json(*s.tuned);
      objectives.push_back(row);
      out.csv += s.set + "," + s.role + ",objective," + std::string(o.name) + ",mean," + std::string(to_string(o.direction)) +
                 "," + std::string(o.unit) + "," + (o.depends_on_Ts ? Ts : "") + "," + number(b) + "," + number(t) +
                 ",," + number(r) + ",,,\n";
    }
    out.csv += s.set + "," + s.role + ",cost,cost,,lower,1,," + number(s.baseline->cost) + "," + number(s.tuned->cost) +
               ",," + number(directed_improvement(s.baseline->cost, s.tuned->cost, true)) + ",,,\n";
    out.csv += s.set + "," + s.role + ",failures,failures,count,lower,runs,," + number(static_cast<double>(s.baseline->failures)) +
               "," + number(static_cast<double>(s.tuned->failures)) + ",," +
               number(directed_improvement(static_cast<double>(s.baseline->failures), static_cast<double>(s.tuned->failures), true)) +
               ",,,\n";
    nlohmann::json requirements = nlohmann::json::array();
    for (std::size_t i = 0; i < s.tuned_check.margins.size(); ++i) {
      const RequirementMargin& t = s.tuned_check.margins[i];
      const RequirementMargin& b = s.baseline_check.margins[i];
      const ObjectiveInfo& o = catalog[t.limit.objective];
      const bool lower = t.limit.sense == LimitSense::at_most;
      const int c = compare(t.value, b.value, lower);
      if (c < 0) worse.push_back("requirement " + t.limit.label());
      if (c > 0) ++better;
      nlohmann::json row = {{"requirement", t.limit.label()},
                            {"objective", o.name},
                            {"aggregate", to_string(t.limit.aggregate)},
                            {"sense", to_string(t.limit.sense)},
                            {"unit", o.unit},
                            {"limit", t.limit.limit},
                            {"baseline", b.value},
                            {"tuned", t.value},
                            {"baseline_margin", -b.g},
                            {"tuned_margin", -t.g},
                            {"tuned_holds", t.holds}};
      if (o.depends_on_Ts) row["Ts"] = ts_json(*s.tuned);
      requirements.push_back(row);
      out.csv += s.set + "," + s.role + ",requirement," + std::string(o.name) + "," + to_string(t.limit.aggregate) + "," +
                 (lower ? "lower" : "higher") + "," + std::string(o.unit) + "," + (o.depends_on_Ts ? Ts : "") + "," +
                 number(b.value) + "," + number(t.value) + "," + number(t.limit.limit) + "," +
                 number(directed_improvement(b.value, t.value, lower)) + "," + number(-b.g) + "," + number(-t.g) + "," +
                 (t.holds ? "true" : "false") + "\n";
    }
    const bool dominates = worse.empty() && better > 0;
    out.json.push_back({{"set", s.set},
                        {"role", s.role},
                        {"scenarios", s.tuned->scenarios.size()},
                        {"Ts", ts_json(*s.tuned)},
                        {"cost", {{"baseline", s.baseline->cost}, {"tuned", s.tuned->cost}}},
                        {"failures", {{"baseline", s.baseline->failures}, {"tuned", s.tuned->failures}}},
                        {"objectives", objectives},
                        {"requirements", requirements},
                        {"requirements_hold", s.tuned_check.feasible},
                        {"total_violation", s.tuned_check.total_violation},
                        {"dominates_baseline", dominates},
                        {"worse_than_baseline_on", worse}});
  }

  for (const Set& s : sets) {
    if (s.tuned_check.margins.empty()) break;
    std::snprintf(line, sizeof line, "\nrequirements on %s set %s (margin = -g, a fraction of the limit; >= 0 holds)\n",
                  s.role.c_str(), s.set.c_str());
    out.table += line;
    std::snprintf(line, sizeof line, "%-46s %11s %11s %11s %8s %s\n", "requirement", "limit", "baseline", "tuned", "margin",
                  "holds");
    out.table += line;
    for (const RequirementMargin& m : s.tuned_check.margins) {
      const std::size_t i = static_cast<std::size_t>(&m - s.tuned_check.margins.data());
      std::snprintf(line, sizeof line, "%-46s %11.5g %11.5g %11.5g %+7.1f%% %s\n", m.limit.label().c_str(), m.limit.limit,
                    s.baseline_check.margins[i].value, m.value, -100.0 * m.g, m.holds ? "yes" : "NO");
      out.table += line;
    }
  }
  for (const nlohmann::json& j : out.json) {
    std::snprintf(line, sizeof line, "%s set %s: tuned %s the baseline", j["role"].get<std::string>().c_str(),
                  j["set"].get<std::string>().c_str(),
                  j["dominates_baseline"].get<bool>() ? "dominates" : "does not dominate");
    out.table += (&j == &out.json.front() ? "\n" : "") + std::string(line);
    const auto& worse = j["worse_than_baseline_on"];
    if (!worse.empty()) {
      out.table += " (worse on";
      for (const auto& w : worse) out.table += " " + w.get<std::string>();
      out.table += ")";
    }
    out.table += "\n";
  }
  return out;
}

}  // namespace smctune
