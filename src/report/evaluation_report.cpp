#include "report/evaluation_report.hpp"

#include <cstdio>

#include "report/atomic_file.hpp"

namespace smctune {

std::string metrics_csv(std::span<const Evaluation> evaluations) {
  std::string out = "law,scenario,status,failed";
  for (const auto& o : objective_catalog()) out += "," + std::string(o.name);
  out += "\n";
  char number[64];
  for (const Evaluation& e : evaluations) {
    for (std::size_t i = 0; i < e.scenarios.size(); ++i) {
      const ScenarioOutcome& s = e.scenarios[i];
      out += std::string(to_string(e.law)) + "," + std::to_string(i) + "," + std::string(to_string(s.status)) + "," +
             (s.failed ? "1" : "0");
      for (double v : s.values) {
        std::snprintf(number, sizeof number, ",%.17g", v);
        out += number;
      }
      out += "\n";
    }
  }
  return out;
}

nlohmann::json evaluation_to_json(const Evaluation& e, const WeightedCost& cost, const ScenarioSet& set) {
  nlohmann::json aggregated = nlohmann::json::object();
  const auto catalog = objective_catalog();
  for (std::size_t k = 0; k < objective_count; ++k) {
    const ObjectiveAggregates& a = e.aggregated[k];
    nlohmann::json entry = {{"mean", a.mean}, {"max", a.max}, {"p90", a.p90}, {"cvar90", a.cvar90},
                            {"unit", catalog[k].unit}, {"better", to_string(catalog[k].direction)}};
    if (catalog[k].depends_on_Ts)  // chattering figures depend on the sample period
      entry["Ts"] = e.Ts_min == e.Ts_max ? nlohmann::json(e.Ts_min) : nlohmann::json::array({e.Ts_min, e.Ts_max});
    aggregated[std::string(catalog[k].name)] = entry;
  }
  nlohmann::json terms = nlohmann::json::array();
  for (std::size_t j = 0; j < cost.terms.size(); ++j) {
    const CostTerm& t = cost.terms[j];
    terms.push_back({{"objective", catalog[t.objective].name},
                     {"aggregate", to_string(t.aggregate)},
                     {"weight", t.weight},
                     {"scale", e.term_scales[j]},
                     {"scale_from_baseline", t.scale_is_baseline},
                     {"value", e.term_values[j]}});
  }
  return {{"law", to_string(e.law)},
          {"cost", e.cost},
          {"failures", e.failures},
          {"success_rate", e.success_rate},
          {"scenarios", e.scenarios.size()},
          {"scenario_set", set.name},
          {"Ts_min", e.Ts_min},
          {"Ts_max", e.Ts_max},
          {"failure_weight", cost.failure_weight},
          {"terms", terms},
          {"aggregated", aggregated}};
}

std::string evaluation_table(std::span<const Evaluation> evaluations, const WeightedCost& cost) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-26s %-15s", "objective (mean / max)", "unit");
  out += buf;
  for (const Evaluation& e : evaluations) {
    std::snprintf(buf, sizeof buf, " %25s", std::string(to_string(e.law)).c_str());
    out += buf;
  }
  out += "\n";
  const auto catalog = objective_catalog();
  for (std::size_t k = 0; k < objective_count; ++k) {
    std::string unit(catalog[k].unit);
    if (catalog[k].depends_on_Ts && !evaluations.empty()) {
      char ts[48];
      std::snprintf(ts, sizeof ts, " @Ts=%g", evaluations.front().Ts_min);
      unit += ts;
    }
    std::snprintf(buf, sizeof buf, "%-26s %-15.15s", std::string(catalog[k].name).c_str(), unit.c_str());
    out += buf;
    for (const Evaluation& e : evaluations) {
      std::snprintf(buf, sizeof buf, " %12.5g / %-10.5g", e.aggregated[k].mean, e.aggregated[k].max);
      out += buf;
    }
    out += "\n";
  }
  std::snprintf(buf, sizeof buf, "\n%-33s", "cost term w*A(objective)  A / scale");
  out += std::string(buf) + "\n";
  for (std::size_t j = 0; j < cost.terms.size(); ++j) {
    const CostTerm& t = cost.terms[j];
    std::snprintf(buf, sizeof buf, "%g*%s(%s)", t.weight, to_string(t.aggregate).c_str(),
                  std::string(catalog[t.objective].name).c_str());
    std::string label = buf;
    std::snprintf(buf, sizeof buf, "%-33.33s", label.c_str());
    out += buf;
    for (const Evaluation& e : evaluations) {
      std::snprintf(buf, sizeof buf, " %12.5g / %-10.5g", e.term_values[j], e.term_scales[j]);
      out += buf;
    }
    out += "\n";
  }
  std::string label;
  std::snprintf(buf, sizeof buf, "%-33s", "failures / scenarios");
  out += buf;
  for (const Evaluation& e : evaluations) {
    std::snprintf(buf, sizeof buf, " %12zu / %-10zu", e.failures, e.scenarios.size());
    out += buf;
  }
  out += "\n";
  std::snprintf(buf, sizeof buf, "cost J (w_fail = %g)", cost.failure_weight);
  label = buf;
  std::snprintf(buf, sizeof buf, "%-33s", label.c_str());
  out += buf;
  for (const Evaluation& e : evaluations) {
    std::snprintf(buf, sizeof buf, " %25.6g", e.cost);
    out += buf;
  }
  out += "\n";
  return out;
}

void write_evaluation_files(const std::string& directory, const ScenarioSet& set, std::span<const Evaluation> evaluations) {
  write_file_atomic(directory + "/scenarios.csv", scenarios_csv(set));
  write_file_atomic(directory + "/metrics.csv", metrics_csv(evaluations));
}

}  // namespace smctune
