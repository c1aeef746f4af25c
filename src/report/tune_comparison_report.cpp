#include "report/tune_comparison_report.hpp"

#include <cstdio>

#include "objectives/objective_catalog.hpp"
#include "util/number_text.hpp"

namespace smctune {
namespace {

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

// A row's first three columns: name, direction, unit.
std::string row_head(const std::string& name, const std::string& direction, const std::string& unit) {
  char line[512];
  std::snprintf(line, sizeof line, "%-27s %-6s %-9s", name.c_str(), direction.c_str(), unit.c_str());
  return line;
}

std::string change_cell(double baseline, double tuned, double improvement) {
  char line[512];
  std::snprintf(line, sizeof line, " | %-9s %11.5g %11.5g %+7.1f%%", "", baseline, tuned, 100.0 * improvement);
  return line;
}

// The objective rows: one per objective, one column group per set; then cost, failures.
std::string objective_rows(const std::vector<SetChange>& sets) {
  const auto catalog = objective_catalog();
  std::string table = "change = relative improvement of the tuned over the baseline gains, (baseline - tuned) / "
                      "|baseline| for lower-is-better objectives (> 0: tuned better)\n";
  table += "column groups, left to right: set (role):";
  for (const SetChange& s : sets) table += (&s == &sets.front() ? " " : ", ") + s.set + " (" + s.role + ")";
  table += "\n";
  table += row_head("objective (mean over set)", "better", "unit");
  char line[512];
  for (const SetChange& s : sets) {
    std::snprintf(line, sizeof line, " | %-9.9s %11s %11s %8s", s.set.c_str(), "baseline", "tuned", "change");
    table += line;
  }
  table += "\n";
  for (std::size_t k = 0; k < objective_count; ++k) {
    const ObjectiveInfo& o = catalog[k];
    std::string unit(o.unit);
    if (o.depends_on_Ts && !sets.empty()) unit += " @Ts=" + ts_text(*sets.front().tuned);
    table += row_head(std::string(o.name), std::string(to_string(o.direction)), unit);
    for (const SetChange& s : sets) {
      const ObjectiveChange& c = s.objectives[k];
      table += change_cell(c.baseline, c.tuned, c.relative_improvement);
    }
    table += "\n";
  }
  for (const char* row : {"cost", "failures"}) {
    table += row_head(row, "lower", row[0] == 'c' ? "1" : "runs");
    for (const SetChange& s : sets) {
      const double b = row[0] == 'c' ? s.baseline->cost : static_cast<double>(s.baseline->failures);
      const double t = row[0] == 'c' ? s.tuned->cost : static_cast<double>(s.tuned->failures);
      table += change_cell(b, t, directed_improvement(b, t, true));
    }
    table += "\n";
  }
  return table;
}

std::string requirement_rows(const std::vector<SetChange>& sets) {
  std::string table;
  char line[512];
  for (const SetChange& s : sets) {
    if (s.requirements.empty()) break;
    std::snprintf(line, sizeof line, "\nrequirements on %s set %s (margin = -g, a fraction of the limit; >= 0 holds)\n",
                  s.role.c_str(), s.set.c_str());
    table += line;
    std::snprintf(line, sizeof line, "%-46s %11s %11s %11s %8s %s\n", "requirement", "limit", "baseline", "tuned", "margin",
                  "holds");
    table += line;
    for (const RequirementChange& r : s.requirements) {
      const RequirementMargin& m = r.tuned;
      std::snprintf(line, sizeof line, "%-46s %11.5g %11.5g %11.5g %+7.1f%% %s\n", m.limit.label().c_str(), m.limit.limit,
                    r.baseline.value, m.value, -100.0 * m.g, m.holds ? "yes" : "NO");
      table += line;
    }
  }
  return table;
}

std::string dominance_lines(const std::vector<SetChange>& sets) {
  std::string table;
  char line[512];
  for (const SetChange& s : sets) {
    std::snprintf(line, sizeof line, "%s set %s: tuned %s the baseline", s.role.c_str(), s.set.c_str(),
                  s.dominates ? "dominates" : "does not dominate");
    table += (&s == &sets.front() ? "\n" : "") + std::string(line);
    if (!s.worse_on.empty()) {
      table += " (worse on";
      for (const std::string& w : s.worse_on) table += " " + w;
      table += ")";
    }
    table += "\n";
  }
  return table;
}

}  // namespace

nlohmann::json comparison_json(const std::vector<SetChange>& sets) {
  const auto catalog = objective_catalog();
  nlohmann::json out = nlohmann::json::array();
  for (const SetChange& s : sets) {
    nlohmann::json objectives = nlohmann::json::array();
    for (const ObjectiveChange& c : s.objectives) {
      const ObjectiveInfo& o = catalog[c.objective];
      nlohmann::json row = {{"objective", o.name}, {"aggregate", "mean"}, {"direction", to_string(o.direction)},
                            {"unit", o.unit},      {"baseline", c.baseline}, {"tuned", c.tuned},
                            {"relative_improvement", c.relative_improvement}};
      if (o.depends_on_Ts) row["Ts"] = ts_json(*s.tuned);
      objectives.push_back(row);
    }
    nlohmann::json requirements = nlohmann::json::array();
    for (const RequirementChange& r : s.requirements) {
      const RequirementMargin& t = r.tuned;
      const ObjectiveInfo& o = catalog[t.limit.objective];
      nlohmann::json row = {{"requirement", t.limit.label()},
                            {"objective", o.name},
                            {"aggregate", to_string(t.limit.aggregate)},
                            {"sense", to_string(t.limit.sense)},
                            {"unit", o.unit},
                            {"limit", t.limit.limit},
                            {"baseline", r.baseline.value},
                            {"tuned", t.value},
                            {"baseline_margin", -r.baseline.g},
                            {"tuned_margin", -t.g},
                            {"tuned_holds", t.holds}};
      if (o.depends_on_Ts) row["Ts"] = ts_json(*s.tuned);
      requirements.push_back(row);
    }
    out.push_back({{"set", s.set},
                   {"role", s.role},
                   {"scenarios", s.tuned->scenarios.size()},
                   {"Ts", ts_json(*s.tuned)},
                   {"cost", {{"baseline", s.baseline->cost}, {"tuned", s.tuned->cost}}},
                   {"failures", {{"baseline", s.baseline->failures}, {"tuned", s.tuned->failures}}},
                   {"objectives", objectives},
                   {"requirements", requirements},
                   {"requirements_hold", s.tuned_check->feasible},
                   {"total_violation", s.tuned_check->total_violation},
                   {"dominates_baseline", s.dominates},
                   {"worse_than_baseline_on", s.worse_on}});
  }
  return out;
}

std::string comparison_csv(const std::vector<SetChange>& sets) {
  const auto catalog = objective_catalog();
  std::string csv = "set,role,kind,metric,aggregate,direction,unit,Ts,baseline,tuned,limit,relative_improvement,"
                    "baseline_margin,tuned_margin,tuned_holds\n";
  for (const SetChange& s : sets) {
    const std::string prefix = s.set + "," + s.role + ",";
    const std::string Ts =
        number_text(s.tuned->Ts_min) + (s.tuned->Ts_min == s.tuned->Ts_max ? "" : ".." + number_text(s.tuned->Ts_max));
    for (const ObjectiveChange& c : s.objectives) {
      const ObjectiveInfo& o = catalog[c.objective];
      csv += prefix + "objective," + std::string(o.name) + ",mean," + std::string(to_string(o.direction)) + "," +
             std::string(o.unit) + "," + (o.depends_on_Ts ? Ts : "") + "," + number_text(c.baseline) + "," +
             number_text(c.tuned) + ",," + number_text(c.relative_improvement) + ",,,\n";
    }
    csv += prefix + "cost,cost,,lower,1,," + number_text(s.baseline->cost) + "," + number_text(s.tuned->cost) + ",," +
           number_text(directed_improvement(s.baseline->cost, s.tuned->cost, true)) + ",,,\n";
    const double fb = static_cast<double>(s.baseline->failures), ft = static_cast<double>(s.tuned->failures);
    csv += prefix + "failures,failures,count,lower,runs,," + number_text(fb) + "," + number_text(ft) + ",," +
           number_text(directed_improvement(fb, ft, true)) + ",,,\n";
    for (const RequirementChange& r : s.requirements) {
      const RequirementMargin& t = r.tuned;
      const ObjectiveInfo& o = catalog[t.limit.objective];
      const bool lower = t.limit.sense == LimitSense::at_most;
      csv += prefix + "requirement," + std::string(o.name) + "," + to_string(t.limit.aggregate) + "," +
             (lower ? "lower" : "higher") + "," + std::string(o.unit) + "," + (o.depends_on_Ts ? Ts : "") + "," +
             number_text(r.baseline.value) + "," + number_text(t.value) + "," + number_text(t.limit.limit) + "," +
             number_text(r.relative_improvement) + "," + number_text(-r.baseline.g) + "," + number_text(-t.g) + "," +
             (t.holds ? "true" : "false") + "\n";
    }
  }
  return csv;
}

std::string comparison_table(const std::vector<SetChange>& sets) {
  return objective_rows(sets) + requirement_rows(sets) + dominance_lines(sets);
}

}  // namespace smctune
