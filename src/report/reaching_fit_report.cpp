#include "report/reaching_fit_report.hpp"

#include <cmath>
#include <cstdio>

#include "report/gnuplot.hpp"
#include "util/number_text.hpp"

namespace smctune {
namespace {

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json law_fit_json(const LawFit& f, bool robust_loss) {
  using nlohmann::json;
  json params = json::array();
  for (const auto& p : f.model.parameters)
    params.push_back({{"name", p.name}, {"value", p.value}, {"standard_error", optional_json(p.standard_error)}});
  json simulated = json::array();
  for (std::size_t i = 0; i < f.simulated_s0.size(); ++i)
    simulated.push_back({{"s0", f.simulated_s0[i]},
                         {"simulated", f.simulated[i]},
                         {"exact", f.simulated_exact[i]},
                         {"relative_difference", (f.simulated[i] - f.simulated_exact[i]) / f.simulated_exact[i]}});
  json law = {
      {"law", std::string(to_string(f.law))},
      {"supremum", optional_json(f.curve.supremum)},
      {"curve", {{"s0", f.curve.s0}, {"exact", f.curve.exact}}},
      {"simulated", simulated},
      {"model",
       {{"form", std::string(to_string(f.model.form))},
        {"justification", f.model.justification},
        {"parameters", params},
        {"max_relative_residual", optional_json(f.model.max_relative_residual)},
        {"rms_relative_residual", optional_json(f.model.rms_relative_residual)},
        {"invalid_evaluations", f.model.invalid_evaluations},
        {"usable", f.model.usable},
        {"termination", f.model.termination},
        {"robust_loss", robust_loss}}},
      {"bound", optional_json(f.bound)},
      {"printed_bound", optional_json(f.printed_bound)},
  };
  if (!f.staged_bound_curve.empty()) law["staged_bound_curve"] = f.staged_bound_curve;
  if (f.pdprl_bound) {
    const FixedTimeBound& b = *f.pdprl_bound;
    law["bound_terms"] = {{"t1_limit_15", b.t1_limit},       {"t1_bound_21", b.t1_bound},
                          {"t2_exact_17", b.t2_exact},       {"t2_bound", b.t2_bound},
                          {"t3_exact_19", b.t3_exact},       {"t3_bound", b.t3_bound},
                          {"printed_22", b.printed_22},      {"printed_22_inner", b.printed_22_inner},
                          {"corrected_22", b.corrected_22},  {"piecewise_exact", b.piecewise_exact},
                          {"t1_exact", optional_json(b.t1_exact)}, {"closed_form_supremum", optional_json(b.supremum)}};
  }
  return law;
}

nlohmann::json surrogate_json(const SurrogateReport& s) {
  using nlohmann::json;
  json models = json::array();
  for (const SurrogateModel& m : s.models) {
    json c = json::array(), se = json::array();
    for (std::size_t i = 0; i < 3; ++i) {
      c.push_back(m.c[i]);
      se.push_back(optional_json(m.c_standard_error[i]));
    }
    models.push_back({{"structure", std::string(to_string(m.structure))},
                      {"c", c},
                      {"c_standard_error", se},
                      {"train_samples", m.train_samples},
                      {"holdout_samples", m.holdout_samples},
                      {"r2_train", m.r2_train},
                      {"r2_holdout", m.r2_holdout},
                      {"max_abs_error_holdout", m.max_abs_error_holdout},
                      {"max_rel_error_holdout", m.max_rel_error_holdout},
                      {"invalid_evaluations", m.invalid_evaluations},
                      {"termination", m.termination}});
  }
  const GainSamplingRanges& g = s.ranges;
  json surrogate = {
      {"seed", s.seed},
      {"ranges",
       {{"gain", {g.gain_min, g.gain_max}},
        {"alpha1", {g.alpha1_min, g.alpha1_max}},
        {"beta2", {g.beta2_min, g.beta2_max}},
        {"eps1_split", {g.split_min, g.split_max}}}},
      {"invalid_samples", s.invalid_samples},
      {"bound_tightness",
       {{"samples", s.tightness.samples},
        {"violations", s.tightness.violations},
        {"min_ratio", s.tightness.min_ratio},
        {"mean_ratio", s.tightness.mean_ratio},
        {"max_ratio", s.tightness.max_ratio}}},
      {"models", models},
  };
  return surrogate;
}

nlohmann::json closed_loop_json(const ClosedLoopReport& c) {
  using nlohmann::json;
  json runs = json::array();
  for (const auto& run : c.runs)
    runs.push_back({{"law", std::string(to_string(run.law))},
                    {"scenario", run.scenario},
                    {"status", std::string(to_string(run.status))},
                    {"s1_initial", optional_json(run.s1_initial)},
                    {"measured", optional_json(run.measured)},
                    {"predicted", run.predicted},
                    {"gap", optional_json(run.gap)}});
  json largest = nullptr;
  if (c.largest_gap) largest = runs[*c.largest_gap];
  return {{"scenario_set", c.scenario_set}, {"threshold", c.threshold}, {"runs", runs}, {"largest_gap", largest}};
}

}  // namespace

nlohmann::json to_json(const ReachingFitReport& r) {
  using nlohmann::json;
  json laws = json::array();
  for (const LawFit& f : r.laws) laws.push_back(law_fit_json(f, r.settings.model.robust));
  json out = {{"study", r.study},
              {"seed", r.seed},
              {"grid", {{"s0_min", r.settings.s0_min}, {"s0_max", r.settings.s0_max}, {"points", r.settings.points}}},
              {"laws", laws},
              {"surrogate", surrogate_json(r.surrogate)}};
  out["closed_loop"] = r.closed_loop ? closed_loop_json(*r.closed_loop) : json(nullptr);
  return out;
}

std::optional<SurrogateModel> surrogate_from_fit_json(const nlohmann::json& fit_json, SurrogateStructure structure) {
  const auto surrogate = fit_json.find("surrogate");
  if (surrogate == fit_json.end() || !surrogate->contains("models")) return std::nullopt;
  for (const auto& m : (*surrogate)["models"]) {
    if (m.value("structure", std::string()) != to_string(structure)) continue;
    const auto& c = m.at("c");
    if (!c.is_array() || c.size() != 3) return std::nullopt;
    SurrogateModel model;
    model.structure = structure;
    for (std::size_t i = 0; i < 3; ++i) {
      if (!c[i].is_number()) return std::nullopt;
      model.c[i] = c[i].get<double>();
      const auto& se = m.at("c_standard_error")[i];
      if (se.is_number()) model.c_standard_error[i] = se.get<double>();
    }
    model.train_samples = m.value("train_samples", std::size_t{0});
    model.holdout_samples = m.value("holdout_samples", std::size_t{0});
    model.r2_train = m.value("r2_train", 0.0);
    model.r2_holdout = m.value("r2_holdout", 0.0);
    model.max_abs_error_holdout = m.value("max_abs_error_holdout", 0.0);
    model.max_rel_error_holdout = m.value("max_rel_error_holdout", 0.0);
    model.termination = m.value("termination", std::string());
    return model;
  }
  return std::nullopt;
}

std::string reaching_time_csv_name(const LawFit& fit, bool simulated) {
  return "reaching_time_" + std::string(to_string(fit.law)) + (simulated ? "_simulated.csv" : ".csv");
}

std::string reaching_time_csv(const LawFit& fit) {
  std::string out = "# s0,exact,model,staged_bound\n";
  for (std::size_t i = 0; i < fit.curve.s0.size(); ++i) {
    out += number_text(fit.curve.s0[i]) + "," + number_text(fit.curve.exact[i]) + ",";
    if (fit.model_curve[i]) out += number_text(*fit.model_curve[i]);
    out += ",";
    if (i < fit.staged_bound_curve.size()) out += number_text(fit.staged_bound_curve[i]);
    out += "\n";
  }
  return out;
}

std::string simulated_reaching_time_csv(const LawFit& fit) {
  std::string out = "# s0,simulated\n";
  for (std::size_t i = 0; i < fit.simulated_s0.size(); ++i)
    out += number_text(fit.simulated_s0[i]) + "," + number_text(fit.simulated[i]) + "\n";
  return out;
}

std::string reaching_time_plot_script(const ReachingFitReport& report, const std::string& stem) {
  const auto colour = [](LawKind law) {
    switch (law) {
      case LawKind::fprl: return "#1f77b4";
      case LawKind::dprl: return "#2ca02c";
      case LawKind::pdprl: break;
    }
    return "#d62728";
  };
  std::string plot = "plot ";
  bool first = true;
  const auto add = [&](const std::string& item) {
    plot += (first ? "" : ", \\\n     ") + item;
    first = false;
  };
  for (const LawFit& f : report.laws) {
    const std::string name(to_string(f.law));
    const std::string lc = std::string(" lc rgb '") + colour(f.law) + "'";
    add("'" + reaching_time_csv_name(f, false) + "' using 1:2 with lines lw 2" + lc + " title '" + name + " exact'");
    add("'" + reaching_time_csv_name(f, false) + "' using 1:3 with lines lw 1.5 dt 2" + lc + " title '" + name +
        " fit (" + std::string(to_string(f.model.form)) + ")'");
    add("'" + reaching_time_csv_name(f, true) + "' using 1:2 with points pt 7 ps 0.8" + lc + " title '" + name +
        " rk4'");
    if (f.bound)
      add(number_text(*f.bound) + " with lines lw 1 dt 3" + lc + " title '" + name + " bound " +
          (f.law == LawKind::pdprl ? "corrected (22)" : "1/(k1(r-1))+1/(k2(1-r1))") + " = " +
          std::to_string(*f.bound).substr(0, 6) + " s'");
    if (!f.staged_bound_curve.empty())
      add("'" + reaching_time_csv_name(f, false) + "' using 1:4 with lines lw 1.5 dt 5" + lc + " title '" + name +
          " (15)+(17)+(19)'");
    if (f.printed_bound)
      add(number_text(*f.printed_bound) + " with lines lw 1 dt 4" + lc + " title '" + name + " (22) as printed = " +
          std::to_string(*f.printed_bound).substr(0, 5) + " s'");
  }
  // Bottom panel: the fit's relative residual model/exact - 1 in percent, per law.
  std::string residual = "plot ";
  for (std::size_t i = 0; i < report.laws.size(); ++i) {
    const LawFit& f = report.laws[i];
    residual += std::string(i ? ", " : "") + "'" + reaching_time_csv_name(f, false) +
                "' using 1:(100*($3/$2-1)) with linespoints pt 7 ps 0.4 lw 1.5 lc rgb '" + colour(f.law) + "' title '" +
                std::string(to_string(f.law)) + "'";
  }
  std::string body;
  body += "set datafile separator ','\nset grid\nset format x '%.0e'\n";
  body += "set xrange [" + number_text(report.settings.s0_min) + ":" + number_text(report.settings.s0_max) + "]\n";
  body += "set multiplot title " + std::string("'Reaching time of s'' = -R(s): ") + report.study + "'\n";
  body += "set lmargin at screen 0.08\nset rmargin at screen 0.62\n";
  body += "set tmargin at screen 0.93\nset bmargin at screen 0.36\n";
  body += "set logscale xy\nset yrange [1e-3:10]\nset key outside right top width -4\n";
  body += "set xlabel ''\nset ylabel 'T(s0) (s)'\n";
  body += plot + "\n";
  body += "set tmargin at screen 0.28\nset bmargin at screen 0.08\n";
  body += "unset logscale y\nset yrange [*:*]\nset key outside right top\n";
  body += "set xlabel 's0'\nset ylabel 'fit - exact (%)'\n";
  body += residual + "\n";
  body += "unset multiplot\n";
  return png_and_svg_script(stem, 1400, 900, body, "(data: reaching_time_<law>[_simulated].csv)");
}

}  // namespace smctune
