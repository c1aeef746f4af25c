#include "report/paper_reproduction_report.hpp"

#include <string>
#include <utility>
#include <vector>

#include "report/atomic_file.hpp"
#include "report/gnuplot.hpp"
#include "report/markdown_html.hpp"
#include "report/simulation_report.hpp"
#include "util/number_text.hpp"

namespace smctune {
namespace {

using nlohmann::json;

std::string fmt(double v, const char* format = "%.4g") { return number_text(v, format); }

// What the report accumulates: the JSON numbers, the Markdown and the data files
// (relative path, content), written together at the end.
struct ReproductionText {
  json result;
  std::string md;
  std::vector<std::pair<std::string, std::string>> files;
};

std::string reaching_curves_csv(const ReachingCurves& curves) {
  std::string csv = "t,fprl,dprl,pdprl\n";
  for (const auto& s : curves.samples)
    csv += fmt(s[0], "%.6g") + "," + fmt(s[1], "%.10g") + "," + fmt(s[2], "%.10g") + "," + fmt(s[3], "%.10g") + "\n";
  return csv;
}

std::string reaching_plot_script() {
  std::string body = "set datafile separator ','\nset grid\nset xlabel 't (s)'\nset ylabel 's'\n"
                     "set multiplot layout 1,3 title 'Fig. 4: s'' = -R(s) from s0 = 1, 5, 50'\n";
  for (const char* s0 : {"1", "5", "50"}) {
    body += std::string("set title 's0 = ") + s0 + "'\nplot for [c=2:4] 'reaching_s0_" + s0 +
            ".csv' using 1:c with lines lw 1.5 title columnhead(c)\n";
  }
  body += "unset multiplot\n";
  return png_and_svg_script("reaching", 1500, 450, body);
}

std::string observer_plot_script() {
  std::string plot =
      "plot 'trajectory_standard.csv' using 1:10 with lines lw 2 title 'd', "
      "'trajectory_standard.csv' using 1:11 with lines lw 1.5 title 'd_hat, standard STDO', "
      "'trajectory_printed.csv' using 1:11 with lines lw 1 title 'd_hat, printed (26)'\n";
  std::string body =
      "set datafile separator ','\nset grid\nset xlabel 't (s)'\nset ylabel 'd, d_hat (rad/s^2)'\n"
      "set multiplot layout 2,1 title 'Fig. 10: d = 0.2 sin t and its estimates (PDPRL)'\n"
      "set title 'full scale'\nset autoscale y\n" + plot +
      "set title 'zoom on d'\nset yrange [-0.3:0.3]\n" + plot + "unset multiplot\n";
  return png_and_svg_script("observer", 1000, 800, body);
}

// Fig. 4 (Section 3.1).
void fig4_section(const PaperReproduction& rep, ReproductionText& out) {
  out.md += "## Fig. 4: reaching time of s' = -R(s) (Section 3.1)\n\n";
  out.md += "T(s0) = ∫0^s0 ds/R(s) by adaptive quadrature (exact) and by integrating s' = -R(s) (rk4); "
            "the paper's values are read off its curves.\n\n";
  out.md += "| law | s0 | paper (s) | exact T (s) | simulated (s) | sup over s0 (s) | paper's value possible? |\n|---|---|---|---|---|---|---|\n";
  json fig4 = json::array();
  for (const ReachingCase& c : rep.fig4) {
    const ReachingTimeReport& r = c.time;
    fig4.push_back({{"law", to_string(r.law)}, {"s0", r.s0}, {"paper", c.paper}, {"exact", r.exact},
                    {"simulated", r.simulated}, {"sup", r.sup ? json(*r.sup) : json(nullptr)}});
    out.md += "| " + std::string(to_string(r.law)) + " | " + fmt(r.s0) + " | " + fmt(c.paper) + " | " + fmt(r.exact) + " | " +
              fmt(r.simulated) + " | " + (r.sup ? fmt(*r.sup) : std::string("none (not fixed-time)")) + " | " +
              (r.sup && c.paper > *r.sup ? std::string("no: above the law's supremum") : std::string("yes")) + " |\n";
  }
  out.result["fig4"] = fig4;
  for (const ReachingCurves& curves : rep.curves)
    out.files.emplace_back("reaching_s0_" + fmt(curves.s0, "%g") + ".csv", reaching_curves_csv(curves));
  out.md += "\n![Fig. 4](reaching.png)\n\n";
}

// Figs. 5-7 (Section 3.2.1).
void section_3_2_1(const PaperReproduction& rep, ReproductionText& out) {
  out.md += "## Figs. 5-7: the closed loop without disturbance (Section 3.2.1)\n\n";
  out.md += "Settling: last exit from the 2 % band of |x1(0)| (pendulum) and from 1 cm (cart); the paper's "
            "\"convergence times\" are read off its curves. γ1, γ2, p, φs are not in the paper: see the study file.\n\n";
  out.md += "| law | status | pendulum: paper (s) | pendulum: smctune (s) | cart: paper (s) | cart: smctune (s) | overshoot x1 (rad) | TV of u (Ts = " +
            fmt(rep.pendulum_Ts) + " s) | max abs u |\n"
            "|---|---|---|---|---|---|---|---|---|\n";
  json s321 = json::array();
  for (const ClosedLoopCase& c : rep.section_3_2_1) {
    const SimulationResult& r = c.result;
    json j = simulation_to_json(c.spec, r);
    j["paper"] = {{"pendulum", c.paper_pendulum}, {"cart", c.paper_cart}};
    s321.push_back(j);
    const std::string name(to_string(c.law));
    out.files.emplace_back("pendulum/trajectory_" + name + ".csv", trajectory_csv(r.trajectory));
    out.md += "| " + name + " | " + std::string(to_string(r.status)) + " | " + fmt(c.paper_pendulum) + " | " +
              fmt(r.metrics.settling_time_x1) + " | " + fmt(c.paper_cart) + " | " + fmt(r.metrics.settling_time_x3) + " | " +
              fmt(r.metrics.overshoot_x1) + " | " + fmt(r.metrics.chattering_tv) + " | " + fmt(r.metrics.max_abs_u) + " |\n";
  }
  out.result["section_3_2_1"] = s321;
  out.md += "\n![Figs. 5-7](pendulum/trajectories.png)\n\n";
}

// Figs. 8-10 (Section 3.2.2).
void section_3_2_2(const PaperReproduction& rep, ReproductionText& out) {
  out.md += "## Figs. 8-10: d = 0.2 sin t, standard against printed observer (Section 3.2.2)\n\n";
  out.md += "The printed (26) puts a derivative on d_hat; taken literally its error dynamics do not converge. "
            "RMS of d - d_hat over the second half of the horizon:\n\n";
  out.md += "| law | observer | status | observer RMS error | pendulum settling (s) | final x3 (m) |\n|---|---|---|---|---|---|\n";
  json s322 = json::array();
  for (const ObserverCase& c : rep.section_3_2_2) {
    const SimulationResult& r = c.result;
    s322.push_back(simulation_to_json(c.spec, r));
    if (c.law == LawKind::pdprl)
      out.files.emplace_back(std::string("observer/trajectory_") + std::string(to_string(c.observer)) + ".csv",
                             trajectory_csv(r.trajectory));
    out.md += "| " + std::string(to_string(c.law)) + " | " + std::string(to_string(c.observer)) + " | " +
              std::string(to_string(r.status)) + " | " + fmt(r.metrics.observer_rms_error) + " | " +
              fmt(r.metrics.settling_time_x1) + " | " + fmt(r.final_state[2]) + " |\n";
  }
  out.result["section_3_2_2"] = s322;
  out.md += "\nThe observer error obeys x2_tilde' = d - d_hat whatever the controller does (u cancels), so its RMS "
            "error is the same for every law: a check of the implementation.\n\n![Fig. 10](observer/observer.png)\n";
}

// Why the PDPRL chatters more with the paper's gains.
void chattering_section(const PaperReproduction& rep, ReproductionText& out) {
  const ReachingGains& g = rep.pendulum_gains;
  out.md += "## Why the PDPRL chatters more with the paper's gains\n\n";
  out.md += "Near the surface (|s| < 1/e) the PDPRL's rate is (ε1 + ε2)|s|^β2, and continuity of (13) at |s| = 1 forces "
            "ε1 + ε2 = k + k1 + k2 = " + fmt(g.eps1 + g.eps2) + "; the FPRL and the DPRL approach 0 as k2|s|^r1 with k2 = " +
            fmt(g.k2) + " (β2 = " + fmt(g.beta2) + ", r1 = " + fmt(g.r1) + "). A sampled sliding mode overshoots s = 0 by about "
            "Ts R(s) each sample, so the larger near-zero gain is the larger switching of u:\n\n";
  out.md += "| law | R(0.001) | R(0.01) | R(0.1) | near-zero gain | TV of u, Section 3.2.1 |\n|---|---|---|---|---|---|\n";
  json rows = json::array();
  for (const ChatteringCase& c : rep.chattering) {
    const std::string name(to_string(c.law));
    out.md += "| " + name + " | " + fmt(c.rate[0]) + " | " + fmt(c.rate[1]) + " | " + fmt(c.rate[2]) + " | " +
              fmt(c.near_zero_gain) + " | " + fmt(c.chattering_tv) + " |\n";
    rows.push_back({{"law", name}, {"rate_at_0.001", c.rate[0]}, {"rate_at_0.01", c.rate[1]}, {"rate_at_0.1", c.rate[2]},
                    {"near_zero_gain", c.near_zero_gain}, {"chattering_tv", c.chattering_tv}});
  }
  const auto& loop = rep.measures.closed_loop;
  out.md += "\nRatio of near-zero gains PDPRL / FPRL = " + fmt((g.eps1 + g.eps2) / g.k2) + "; ratio of the measured TV = " +
            fmt(loop.at("pdprl").chattering_tv / loop.at("fprl").chattering_tv) + ".\n\n";
  out.result["chattering_explanation"] = rows;
}

// The identified values: a table per parameter, the cases, and Section 3.2.1 again.
void identification_section(const PaperReproduction& rep, ReproductionText& out) {
  const SurfaceIdentification& ident = *rep.identification;
  const SettlingIdentificationSettings& settings = ident.settings;
  const SettlingIdentification& id = ident.result;
  out.md += "## Identification of γ1, γ2, p, φs (not given by the paper)\n\n";
  out.md += "Least squares on the six printed convergence times (pendulum and cart of the three laws, Section 3.2.1): "
            "minimise the RMS difference r between smctune's settling times and the printed ones over the box below. "
            "The settling times are read on the 1 ms sample grid, so r is piecewise constant in the parameters: the "
            "search is derivative-free: NLopt GN_DIRECT_L over the box (" + std::to_string(settings.global_evaluations) +
            " evaluations) and " + std::to_string(settings.starts) + " seeded random points (seed " +
            std::to_string(settings.seed) + "), the best " + std::to_string(settings.local_searches) +
            " distinct ones refined by LN_NELDERMEAD; " + std::to_string(id.evaluations) +
            " evaluations of r in all (each three closed-loop runs).\n\n";
  out.md += "| parameter | range | identified | consistent points: min | max | profile: least r (s) at each value |\n|---|---|---|---|---|---|\n";
  json values = json::array();
  for (std::size_t i = 0; i < id.values.size(); ++i) {
    const IdentifiedValue& v = id.values[i];
    const IdentifiedParameter& p = settings.parameters[i];
    std::string profile;
    json pj = json::array();
    for (const auto& q : v.profile) {
      profile += (profile.empty() ? "" : ", ") + fmt(q.value, "%.3g") + ": " + fmt(q.residual, "%.3g");
      pj.push_back({{"value", q.value}, {"residual", q.residual}});
    }
    out.md += "| " + v.name + " | [" + fmt(p.lower) + ", " + fmt(p.upper) + "]" + (p.log_scale ? " log" : "") + " | " +
              fmt(v.value) + " | " + fmt(v.consistent_min) + " | " + fmt(v.consistent_max) + " | " +
              (profile.empty() ? std::string("-") : profile) + " |\n";
    values.push_back({{"name", v.name}, {"value", v.value}, {"consistent_min", v.consistent_min},
                      {"consistent_max", v.consistent_max}, {"profile", pj}});
  }
  out.md += "\nResidual r = " + fmt(id.residual) + " s RMS, largest single error " + fmt(id.max_abs_error) + " s. " +
            std::to_string(id.consistent_points) + " evaluated points lie within " + fmt(settings.consistent_within) +
            " s of the best r (half the 0.1 s the paper prints its times to): their range is the spread above; a wide "
            "spread or a flat profile means the six numbers do not determine that parameter.\n\n";
  out.md += "| law | pendulum: paper (s) | at the identified values (s) | cart: paper (s) | at the identified values (s) | status |\n|---|---|---|---|---|---|\n";
  json case_json = json::array();
  for (const SettlingCaseResult& c : id.cases) {
    out.md += "| " + c.label + " | " + fmt(c.pendulum_target) + " | " + fmt(c.pendulum) + " | " + fmt(c.cart_target) + " | " +
              fmt(c.cart) + " | " + std::string(to_string(c.status)) + " |\n";
    case_json.push_back({{"law", c.label}, {"pendulum", c.pendulum}, {"cart", c.cart}, {"pendulum_paper", c.pendulum_target},
                         {"cart_paper", c.cart_target}, {"status", to_string(c.status)}});
  }
  json terminations = id.local_terminations;
  out.result["identification"] = {{"values", values}, {"residual", id.residual}, {"max_abs_error", id.max_abs_error},
                                  {"evaluations", id.evaluations}, {"consistent_points", id.consistent_points},
                                  {"consistent_within", settings.consistent_within}, {"cases", case_json},
                                  {"local_terminations", terminations}};
  out.md += "\nSection 3.2.1 at the identified values, against the shipped ones (";
  for (std::size_t i = 0; i < id.values.size(); ++i) out.md += (i ? ", " : "") + id.values[i].name + " = " + fmt(ident.shipped[i]);
  out.md += "):\n\n| law | pendulum settling (s): shipped | identified | cart settling (s): shipped | identified | overshoot x1 (rad): shipped | identified | TV of u: shipped | identified |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : paper_section_3_2_1) {
    const std::string name(to_string(row.law));
    const ClosedLoopMetrics& m = rep.measures.closed_loop.at(name);
    const ClosedLoopMetrics& r = ident.loop.at(name);
    out.md += "| " + name + " | " + fmt(m.settling_time_x1) + " | " + fmt(r.settling_time_x1) + " | " + fmt(m.settling_time_x3) +
              " | " + fmt(r.settling_time_x3) + " | " + fmt(m.overshoot_x1) + " | " + fmt(r.overshoot_x1) + " | " +
              fmt(m.chattering_tv) + " | " + fmt(r.chattering_tv) + " |\n";
  }
  out.md += "\n";
}

// The three laws, each tuned (when their results exist).
void tuned_comparison_section(const TunedComparison& comparison, ReproductionText& out) {
  out.md += "## The three laws, each tuned under the same budget and requirements\n\n";
  if (!comparison.missing.empty()) {
    out.md += "Not run: `" + comparison.missing.string() + "` is missing (`make results` runs `smctune tune "
              "studies/compare-laws-<law>.toml` for the three laws).\n\n";
    return;
  }
  out.md += "`studies/compare-laws.toml`: the same 16 tuning scenarios, cost (scales from the paper's PDPRL), absolute "
            "requirements and evaluation budget for each law, each started from the paper's gains; judged on the "
            "16 held-out scenarios none was tuned on (means over the set).\n\n";
  out.md += "| law | status | evaluations | cost J, tuning | cost J, held out | settling x1 (s) | settling x3 (s) | TV of u | max abs u |\n"
            "|---|---|---|---|---|---|---|---|---|\n";
  json rows = json::array();
  for (const TunedLaw& t : comparison.laws) {
    out.md += "| " + t.law + " | " + t.status + " | " + std::to_string(t.evaluations) + " | " + fmt(t.tuning_cost) + " | " +
              fmt(t.heldout_cost) + " | " + fmt(t.settling_x1) + " | " + fmt(t.settling_x3) + " | " + fmt(t.chattering_tv) +
              " | " + fmt(t.max_abs_u) + " |\n";
    rows.push_back({{"law", t.law}, {"status", t.status}, {"tuning_cost", t.tuning_cost}, {"heldout_cost", t.heldout_cost}});
  }
  out.md += "\n";
  out.result["tuned_comparison"] = rows;
}

// The claims table (markdown) and result["claims"].
std::string claims_section(const PaperReproduction& rep, json& result) {
  const bool identified = !rep.measures.identified_loop.empty();
  std::string md = "## The paper's claims\n\nEach claim is judged by the rule in its row, on the numbers of the sections "
                   "below (with the paper's gains and the shipped γ1, γ2, p, φs";
  md += identified ? "; the last columns at the identified γ1, γ2, p, φs, where the claim depends on them).\n\n" : ").\n\n";
  md += identified ? "| claim | rule | measured | verdict | measured at the identified values | verdict |\n|---|---|---|---|---|---|\n"
                   : "| claim | rule | measured | verdict |\n|---|---|---|---|\n";
  // A '|' inside a cell (|x1(0)|) is escaped, or it would split the cell.
  const auto cell = [](std::string text) {
    for (std::size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2) text.insert(at, "\\");
    return text;
  };
  json cj = json::array();
  for (const Claim& c : rep.claims) {
    const std::string verdict = c.holds ? "reproduced" : "not reproduced";
    md += "| " + cell(c.claim) + " | " + cell(c.rule) + " | " + cell(c.measured) + " | **" + verdict + "** |";
    if (identified)
      md += " " + cell(c.holds_identified ? c.measured_identified : std::string("(does not depend on them)")) + " | " +
            (c.holds_identified ? std::string("**") + (*c.holds_identified ? "reproduced" : "not reproduced") + "**"
                                : std::string("-")) +
            " |";
    md += "\n";
    json j = {{"claim", c.claim}, {"rule", c.rule}, {"measured", c.measured}, {"reproduced", c.holds}};
    if (c.holds_identified) j["reproduced_at_identified_values"] = *c.holds_identified;
    cj.push_back(j);
  }
  result["claims"] = cj;
  return md + "\n";
}

}  // namespace

json write_paper_reproduction(const PaperReproduction& rep, const std::filesystem::path& out) {
  const ReproductionInputs& in = rep.inputs;
  ReproductionText text;
  std::string header = "# smctune: reproduction of the paper's simulations\n\n";
  header += "Sliding Mode Control of Underactuated Nonlinear Systems Based on Piecewise Double Power Reaching Law: "
            "its Fig. 4, Section 3.2.1 and Section 3.2.2 regenerated, each claim judged. Regenerate with `smctune "
            "reproduce` (studies `" + in.reaching_study.string() + "`, `" + in.pendulum_study.string() + "`, `" +
            in.disturbed_study.string() + "`). smctune " SMCTUNE_VERSION ".\n\n";
  fig4_section(rep, text);
  section_3_2_1(rep, text);
  section_3_2_2(rep, text);
  chattering_section(rep, text);
  if (rep.identification) identification_section(rep, text);
  if (rep.tuned_comparison) tuned_comparison_section(*rep.tuned_comparison, text);
  text.md = header + claims_section(rep, text.result) + text.md;

  std::vector<std::string> laws;
  for (const ClosedLoopCase& c : rep.section_3_2_1) laws.emplace_back(to_string(c.law));
  for (const auto& [path, content] : text.files) write_file_atomic(out / path, content);
  render_gnuplot(out / "reaching.gp", reaching_plot_script());
  render_gnuplot(out / "pendulum" / "trajectories.gp", trajectory_plot_script(laws, "trajectories", "Section 3.2.1 (d = 0)"));
  render_gnuplot(out / "observer" / "observer.gp", observer_plot_script());
  write_file_atomic(out / "reproduce.json", text.result.dump(2) + "\n");
  write_file_atomic(out / "report.md", text.md);
  write_file_atomic(out / "report.html", markdown_to_html(text.md, out, "smctune: reproduction of the paper's simulations"));
  return text.result;
}

}  // namespace smctune
