#include "report/paper_reproduction.hpp"

#include <array>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "report/atomic_file.hpp"
#include "report/gnuplot.hpp"
#include "report/markdown_html.hpp"
#include "report/run_record.hpp"
#include "sim/controller_parameters.hpp"
#include "report/simulation_report.hpp"
#include "sim/reaching_time.hpp"
#include "sim/rk4.hpp"
#include "fit/fixed_time_bound.hpp"
#include "study/study.hpp"
#include "tune/settling_identification.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

// Values the paper prints (read off its figures by its authors).
struct PaperReaching {
  LawKind law;
  std::array<double, 3> times;  // s0 = 1, 5, 50
};
constexpr std::array<double, 3> kFig4Initial = {1.0, 5.0, 50.0};
constexpr std::array<PaperReaching, 3> kFig4 = {{{LawKind::fprl, {0.18, 0.41, 1.3}},
                                                 {LawKind::dprl, {0.18, 0.37, 0.51}},
                                                 {LawKind::pdprl, {0.24, 0.32, 0.5}}}};
struct PaperClosedLoop {
  LawKind law;
  double pendulum, cart;  // convergence times of Section 3.2.1 (s)
};
constexpr std::array<PaperClosedLoop, 3> kSection321 = {{{LawKind::fprl, 6.5, 6.7},
                                                         {LawKind::dprl, 6.4, 6.9},
                                                         {LawKind::pdprl, 6.2, 6.5}}};

std::string fmt(double v, const char* format = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// s(t) of s' = -R(s) on a fixed grid for the Fig. 4 figure (RK4, h = 1e-4 s; a plotting
// aid only: the reported times come from reaching_time_quadrature/_simulated).
std::string reaching_curves_csv(const ReachingGains& gains, double s0, double t_end) {
  std::string csv = "t,fprl,dprl,pdprl\n";
  std::array<double, 3> s{s0, s0, s0};
  const double h = 1e-4;
  const long n = std::lround(t_end / h);
  for (long i = 0; i <= n; ++i) {
    if (i % 20 == 0) csv += fmt(i * h, "%.6g") + "," + fmt(s[0], "%.10g") + "," + fmt(s[1], "%.10g") + "," + fmt(s[2], "%.10g") + "\n";
    for (int l = 0; l < 3; ++l) {
      with_reaching_law(static_cast<LawKind>(l), gains, [&](const auto& law) {
        const auto f = [&](double, const std::array<double, 1>& y) { return std::array<double, 1>{-law.rate(y[0])}; };
        s[l] = rk4_step(f, i * h, std::array<double, 1>{s[l]}, h)[0];
        if (std::abs(s[l]) < 1e-12 || s[l] * s0 < 0.0) s[l] = 0.0;  // reached: stays on the surface
      });
    }
  }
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

// What the reproduction accumulates: the JSON numbers, the report and the data files
// (relative path, content), written together once every case has run.
struct Reproduction {
  nlohmann::json result;
  std::string md;
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> pendulum_laws;  // trajectories of Figs. 5-7
  // What the claims table (claims_section) judges, measured by the sections.
  std::map<std::string, std::array<double, 3>> fig4_exact;  // law -> T(s0) at s0 = 1, 5, 50
  std::map<std::string, double> fig4_sup;                   // law -> sup T (fixed-time laws)
  std::map<std::string, ClosedLoopMetrics> closed_loop;     // law -> Section 3.2.1 metrics, shipped values
  std::map<std::string, ClosedLoopMetrics> identified_loop; // the same at the identified values
  double x1_initial = 0.0;                                  // rad
  double observer_rms = 0.0, printed_observer_rms = 0.0, d_rms = 0.0;  // Section 3.2.2, PDPRL
  std::optional<SettlingIdentification> identification;
  // The three laws tuned (compare-laws-<law>/tuned.json): law -> held-out cost, feasible.
  std::map<std::string, std::pair<double, bool>> tuned_laws;
  double sup_pdprl = 0.0, printed_22 = 0.0, corrected_22 = 0.0;
};

// Fig. 4 (Section 3.1): reaching times of s' = -R(s) from s0 = 1, 5, 50.
void reproduce_fig4(const Study& reaching, Reproduction& rep) {
  rep.md += "## Fig. 4: reaching time of s' = -R(s) (Section 3.1)\n\n";
  rep.md += "T(s0) = ∫0^s0 ds/R(s) by adaptive quadrature (exact) and by integrating s' = -R(s) (rk4); "
        "the paper's values are read off its curves.\n\n";
  rep.md += "| law | s0 | paper (s) | exact T (s) | simulated (s) | sup over s0 (s) | paper's value possible? |\n|---|---|---|---|---|---|---|\n";
  nlohmann::json fig4 = nlohmann::json::array();
  for (const auto& row : kFig4) {
    for (std::size_t i = 0; i < kFig4Initial.size(); ++i) {
      const ReachingTimeReport r = reaching_time_report(row.law, reaching.controller.gains, kFig4Initial[i]);
      rep.fig4_exact[std::string(to_string(row.law))][i] = r.exact;
      if (r.sup) rep.fig4_sup[std::string(to_string(row.law))] = *r.sup;
      fig4.push_back({{"law", to_string(row.law)}, {"s0", r.s0}, {"paper", row.times[i]}, {"exact", r.exact},
                      {"simulated", r.simulated}, {"sup", r.sup ? nlohmann::json(*r.sup) : nlohmann::json(nullptr)}});
      rep.md += "| " + std::string(to_string(row.law)) + " | " + fmt(r.s0) + " | " + fmt(row.times[i]) + " | " +
            fmt(r.exact) + " | " + fmt(r.simulated) + " | " + (r.sup ? fmt(*r.sup) : std::string("none (not fixed-time)")) +
            " | " + (r.sup && row.times[i] > *r.sup ? std::string("no: above the law's supremum") : std::string("yes")) + " |\n";
    }
  }
  rep.result["fig4"] = fig4;
  for (double s0 : kFig4Initial)
    rep.files.emplace_back("reaching_s0_" + fmt(s0, "%g") + ".csv", reaching_curves_csv(reaching.controller.gains, s0, s0 > 10 ? 1.5 : 0.8));
  rep.md += "\n![Fig. 4](reaching.png)\n\n";
}

// Figs. 5-7 (Section 3.2.1): the closed loop without disturbance.
void reproduce_section_3_2_1(const Study& pendulum, Reproduction& rep) {
  rep.md += "## Figs. 5-7: the closed loop without disturbance (Section 3.2.1)\n\n";
  rep.md += "Settling: last exit from the 2 % band of |x1(0)| (pendulum) and from 1 cm (cart); the paper's "
        "\"convergence times\" are read off its curves. γ1, γ2, p, φs are not in the paper: see the study file.\n\n";
  rep.md += "| law | status | pendulum: paper (s) | pendulum: smctune (s) | cart: paper (s) | cart: smctune (s) | overshoot x1 (rad) | TV of u (Ts = " +
            fmt(pendulum.simulation.Ts) + " s) | max abs u |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json s321 = nlohmann::json::array();
  Study pendulum_run = pendulum;
  pendulum_run.simulation.record_every = std::max(1, static_cast<int>(std::lround(0.01 / pendulum.simulation.Ts)));
  for (const auto& row : kSection321) {
    const ClosedLoopSpec spec = pendulum_run.closed_loop(row.law);
    const SimulationResult r = simulate(spec);
    rep.closed_loop[std::string(to_string(row.law))] = r.metrics;
    rep.x1_initial = spec.x0[0];
    nlohmann::json j = simulation_to_json(spec, r);
    j["paper"] = {{"pendulum", row.pendulum}, {"cart", row.cart}};
    s321.push_back(j);
    const std::string name(to_string(row.law));
    rep.pendulum_laws.push_back(name);
    rep.files.emplace_back("pendulum/trajectory_" + name + ".csv", trajectory_csv(r.trajectory));
    rep.md += "| " + name + " | " + std::string(to_string(r.status)) + " | " + fmt(row.pendulum) + " | " +
          fmt(r.metrics.settling_time_x1) + " | " + fmt(row.cart) + " | " + fmt(r.metrics.settling_time_x3) + " | " +
          fmt(r.metrics.overshoot_x1) + " | " + fmt(r.metrics.chattering_tv) + " | " + fmt(r.metrics.max_abs_u) + " |\n";
  }
  rep.result["section_3_2_1"] = s321;
  rep.md += "\n![Figs. 5-7](pendulum/trajectories.png)\n\n";
}

// Figs. 8-10 (Section 3.2.2): d = 0.2 sin t, standard against printed observer.
void reproduce_section_3_2_2(const Study& disturbed, Reproduction& rep) {
  rep.md += "## Figs. 8-10: d = 0.2 sin t, standard against printed observer (Section 3.2.2)\n\n";
  rep.md += "The printed (26) puts a derivative on d_hat; taken literally its error dynamics do not converge. "
        "RMS of d - d_hat over the second half of the horizon:\n\n";
  rep.md += "| law | observer | status | observer RMS error | pendulum settling (s) | final x3 (m) |\n|---|---|---|---|---|---|\n";
  nlohmann::json s322 = nlohmann::json::array();
  for (ObserverKind kind : {ObserverKind::standard, ObserverKind::printed}) {
    for (LawKind law : disturbed.laws) {
      Study run = disturbed;
      run.controller.observer = kind;
      if (law == LawKind::pdprl) run.simulation.record_every = std::max(1, static_cast<int>(std::lround(0.01 / run.simulation.Ts)));
      const ClosedLoopSpec spec = run.closed_loop(law);
      const SimulationResult r = simulate(spec);
      s322.push_back(simulation_to_json(spec, r));
      if (law == LawKind::pdprl) {
        rep.files.emplace_back(std::string("observer/trajectory_") + std::string(to_string(kind)) + ".csv", trajectory_csv(r.trajectory));
        (kind == ObserverKind::standard ? rep.observer_rms : rep.printed_observer_rms) = r.metrics.observer_rms_error;
        // RMS of d over the observer's window (t >= horizon / 2), from the recorded samples.
        const double from = run.simulation.observer_window_start >= 0.0 ? run.simulation.observer_window_start
                                                                         : run.simulation.horizon / 2.0;
        double sum = 0.0;
        std::size_t n = 0;
        for (const Sample& sample : r.trajectory)
          if (sample.t >= from) {
            sum += sample.d * sample.d;
            ++n;
          }
        if (kind == ObserverKind::standard && n > 0) rep.d_rms = std::sqrt(sum / static_cast<double>(n));
      }
      rep.md += "| " + std::string(to_string(law)) + " | " + std::string(to_string(kind)) + " | " +
            std::string(to_string(r.status)) + " | " + fmt(r.metrics.observer_rms_error) + " | " +
            fmt(r.metrics.settling_time_x1) + " | " + fmt(r.final_state[2]) + " |\n";
    }
  }
  rep.result["section_3_2_2"] = s322;
  rep.md += "\nThe observer error obeys x2_tilde' = d - d_hat whatever the controller does (u cancels), so its RMS "
        "error is the same for every law: a check of the implementation.\n\n![Fig. 10](observer/observer.png)\n";
}

// γ1, γ2, p, φs identified on the six printed settling times (tune/settling_identification.hpp),
// then Section 3.2.1 re-run at the identified values.
void identify_surface_parameters(const Study& pendulum, const SettlingIdentificationSettings& settings, Reproduction& rep) {
  std::vector<SettlingCase> cases;
  for (const auto& row : kSection321) cases.push_back({std::string(to_string(row.law)), pendulum.closed_loop(row.law), row.pendulum, row.cart});
  const SettlingIdentification id = identify_settling_parameters(cases, settings);
  rep.identification = id;
  rep.md += "## Identification of γ1, γ2, p, φs (not given by the paper)\n\n";
  rep.md += "Least squares on the six printed convergence times (pendulum and cart of the three laws, Section 3.2.1): "
            "minimise the RMS difference r between smctune's settling times and the printed ones over the box below. "
            "The settling times are read on the 1 ms sample grid, so r is piecewise constant in the parameters: the "
            "search is derivative-free: NLopt GN_DIRECT_L over the box (" + std::to_string(settings.global_evaluations) +
            " evaluations) and " + std::to_string(settings.starts) + " seeded random points (seed " +
            std::to_string(settings.seed) + "), the best " + std::to_string(settings.local_searches) +
            " distinct ones refined by LN_NELDERMEAD; " + std::to_string(id.evaluations) +
            " evaluations of r in all (each three closed-loop runs).\n\n";
  rep.md += "| parameter | range | identified | consistent points: min | max | profile: least r (s) at each value |\n|---|---|---|---|---|---|\n";
  nlohmann::json values = nlohmann::json::array();
  for (std::size_t i = 0; i < id.values.size(); ++i) {
    const IdentifiedValue& v = id.values[i];
    const IdentifiedParameter& p = settings.parameters[i];
    std::string profile;
    nlohmann::json pj = nlohmann::json::array();
    for (const auto& q : v.profile) {
      profile += (profile.empty() ? "" : ", ") + fmt(q.value, "%.3g") + ": " + fmt(q.residual, "%.3g");
      pj.push_back({{"value", q.value}, {"residual", q.residual}});
    }
    rep.md += "| " + v.name + " | [" + fmt(p.lower) + ", " + fmt(p.upper) + "]" + (p.log_scale ? " log" : "") + " | " +
              fmt(v.value) + " | " + fmt(v.consistent_min) + " | " + fmt(v.consistent_max) + " | " +
              (profile.empty() ? std::string("-") : profile) + " |\n";
    values.push_back({{"name", v.name}, {"value", v.value}, {"consistent_min", v.consistent_min},
                      {"consistent_max", v.consistent_max}, {"profile", pj}});
  }
  rep.md += "\nResidual r = " + fmt(id.residual) + " s RMS, largest single error " + fmt(id.max_abs_error) + " s. " +
            std::to_string(id.consistent_points) + " evaluated points lie within " + fmt(settings.consistent_within) +
            " s of the best r (half the 0.1 s the paper prints its times to): their range is the spread above; a wide "
            "spread or a flat profile means the six numbers do not determine that parameter.\n\n";
  rep.md += "| law | pendulum: paper (s) | at the identified values (s) | cart: paper (s) | at the identified values (s) | status |\n|---|---|---|---|---|---|\n";
  nlohmann::json case_json = nlohmann::json::array();
  for (const SettlingCaseResult& c : id.cases) {
    rep.md += "| " + c.label + " | " + fmt(c.pendulum_target) + " | " + fmt(c.pendulum) + " | " + fmt(c.cart_target) + " | " +
              fmt(c.cart) + " | " + std::string(to_string(c.status)) + " |\n";
    case_json.push_back({{"law", c.label}, {"pendulum", c.pendulum}, {"cart", c.cart}, {"pendulum_paper", c.pendulum_target},
                         {"cart_paper", c.cart_target}, {"status", to_string(c.status)}});
  }
  nlohmann::json terminations = id.local_terminations;
  rep.result["identification"] = {{"values", values}, {"residual", id.residual}, {"max_abs_error", id.max_abs_error},
                                  {"evaluations", id.evaluations}, {"consistent_points", id.consistent_points},
                                  {"consistent_within", settings.consistent_within}, {"cases", case_json},
                                  {"local_terminations", terminations}};

  // Section 3.2.1 again at the identified values: what changes.
  Study identified = pendulum;
  for (const IdentifiedValue& v : id.values) controller_parameter(identified.controller, v.name) = v.value;
  rep.md += "\nSection 3.2.1 at the identified values, against the shipped ones (" ;
  for (std::size_t i = 0; i < id.values.size(); ++i)
    rep.md += (i ? ", " : "") + id.values[i].name + " = " + fmt(controller_parameter(pendulum.controller, id.values[i].name));
  rep.md += "):\n\n| law | pendulum settling (s): shipped | identified | cart settling (s): shipped | identified | overshoot x1 (rad): shipped | identified | TV of u: shipped | identified |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : kSection321) {
    const std::string name(to_string(row.law));
    const SimulationResult r = simulate(identified.closed_loop(row.law));
    rep.identified_loop[name] = r.metrics;
    const ClosedLoopMetrics& m = rep.closed_loop[name];
    rep.md += "| " + name + " | " + fmt(m.settling_time_x1) + " | " + fmt(r.metrics.settling_time_x1) + " | " +
              fmt(m.settling_time_x3) + " | " + fmt(r.metrics.settling_time_x3) + " | " + fmt(m.overshoot_x1) + " | " +
              fmt(r.metrics.overshoot_x1) + " | " + fmt(m.chattering_tv) + " | " + fmt(r.metrics.chattering_tv) + " |\n";
  }
  rep.md += "\n";
}

// Why the PDPRL chatters more with the paper's gains: near s = 0 its rate is
// (eps1 + eps2)|s|^beta2 and continuity at |s| = 1 forces eps1 + eps2 = k + k1 + k2,
// against k2 |s|^r1 (+ a vanishing term) for the FPRL and the DPRL.
void chattering_section(const Study& pendulum, Reproduction& rep) {
  const ReachingGains& g = pendulum.controller.gains;
  rep.md += "## Why the PDPRL chatters more with the paper's gains\n\n";
  rep.md += "Near the surface (|s| < 1/e) the PDPRL's rate is (ε1 + ε2)|s|^β2, and continuity of (13) at |s| = 1 forces "
            "ε1 + ε2 = k + k1 + k2 = " + fmt(g.eps1 + g.eps2) + "; the FPRL and the DPRL approach 0 as k2|s|^r1 with k2 = " +
            fmt(g.k2) + " (β2 = " + fmt(g.beta2) + ", r1 = " + fmt(g.r1) + "). A sampled sliding mode overshoots s = 0 by about "
            "Ts R(s) each sample, so the larger near-zero gain is the larger switching of u:\n\n";
  rep.md += "| law | R(0.001) | R(0.01) | R(0.1) | near-zero gain | TV of u, Section 3.2.1 |\n|---|---|---|---|---|---|\n";
  nlohmann::json rows = nlohmann::json::array();
  for (LawKind law : {LawKind::fprl, LawKind::dprl, LawKind::pdprl}) {
    std::array<double, 3> rate{};
    with_reaching_law(law, g, [&](const auto& l) {
      rate = {l.rate(1e-3), l.rate(1e-2), l.rate(1e-1)};
    });
    const double gain = law == LawKind::pdprl ? g.eps1 + g.eps2 : g.k2;
    const std::string name(to_string(law));
    const double tv = rep.closed_loop.contains(name) ? rep.closed_loop[name].chattering_tv : 0.0;
    rep.md += "| " + name + " | " + fmt(rate[0]) + " | " + fmt(rate[1]) + " | " + fmt(rate[2]) + " | " + fmt(gain) + " | " +
              fmt(tv) + " |\n";
    rows.push_back({{"law", name}, {"rate_at_0.001", rate[0]}, {"rate_at_0.01", rate[1]}, {"rate_at_0.1", rate[2]},
                    {"near_zero_gain", gain}, {"chattering_tv", tv}});
  }
  rep.md += "\nRatio of near-zero gains PDPRL / FPRL = " + fmt((g.eps1 + g.eps2) / g.k2) + "; ratio of the measured TV = " +
            fmt(rep.closed_loop["pdprl"].chattering_tv / rep.closed_loop["fprl"].chattering_tv) + ".\n\n";
  rep.result["chattering_explanation"] = rows;
}

// The three laws tuned under the same budget and requirements (studies/compare-laws*.toml),
// read from <dir>/compare-laws-<law>/tuned.json when all three exist.
void tuned_comparison_section(const std::filesystem::path& dir, Reproduction& rep) {
  rep.md += "## The three laws, each tuned under the same budget and requirements\n\n";
  std::map<std::string, nlohmann::json> tuned;
  for (const char* law : {"fprl", "dprl", "pdprl"}) {
    const std::filesystem::path file = dir / (std::string("compare-laws-") + law) / "tuned.json";
    std::error_code missing;
    if (!std::filesystem::exists(file, missing)) {
      rep.md += "Not run: `" + file.string() + "` is missing (`make results` runs `smctune tune "
                "studies/compare-laws-<law>.toml` for the three laws).\n\n";
      return;
    }
    // Bounded like every run-folder file (a regular file of at most 1 GiB, JSON nested at
    // most 64 deep; report/run_record.hpp): StudyError otherwise.
    tuned[law] = read_run_json(file);
  }
  rep.md += "`studies/compare-laws.toml`: the same 16 tuning scenarios, cost (scales from the paper's PDPRL), absolute "
            "requirements and evaluation budget for each law, each started from the paper's gains; judged on the "
            "16 held-out scenarios none was tuned on (means over the set).\n\n";
  rep.md += "| law | status | evaluations | cost J, tuning | cost J, held out | settling x1 (s) | settling x3 (s) | TV of u | max abs u |\n"
            "|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [law, tuned_law] : tuned) {
    const nlohmann::json& t = tuned_law;  // a structured binding cannot be captured before C++20 in clang 14
    const auto mean_of = [&t](const char* set, const char* objective, const char* aggregate) {
      return t.at(set).at("aggregated").at(objective).at(aggregate).get<double>();
    };
    const double tuning_cost = t.at("tuning_set").at("cost").get<double>();
    const double heldout_cost = t.at("heldout_set").at("cost").get<double>();
    const bool feasible = t.at("status").get<std::string>() != "infeasible";
    rep.tuned_laws[law] = {heldout_cost, feasible};
    rep.md += "| " + law + " | " + t.at("status").get<std::string>() + " | " + std::to_string(t.at("evaluations").get<std::size_t>()) +
              " | " + fmt(tuning_cost) + " | " + fmt(heldout_cost) + " | " + fmt(mean_of("heldout_set", "settling_time_x1", "mean")) +
              " | " + fmt(mean_of("heldout_set", "settling_time_x3", "mean")) + " | " +
              fmt(mean_of("heldout_set", "chattering_tv", "mean")) + " | " + fmt(mean_of("heldout_set", "max_abs_u", "max")) + " |\n";
    rows.push_back({{"law", law}, {"status", t.at("status")}, {"tuning_cost", tuning_cost}, {"heldout_cost", heldout_cost}});
  }
  rep.md += "\n";
  rep.result["tuned_comparison"] = rows;
}

// The paper's claims, each judged by a rule on the numbers above (docs/reports.md).
// One of the paper's claims, judged by `rule` on the numbers the sections measured (and,
// where it depends on γ1, γ2, p, φs, again at the identified values).
struct Claim {
  std::string claim, rule, measured, measured_identified;
  bool holds = false;
  std::optional<bool> holds_identified;
};

// A closed-loop claim's check on one set of per-law metrics: whether it holds, and what was measured.
using LoopCheck = std::function<bool(const std::map<std::string, ClosedLoopMetrics>&, std::string& measured)>;

std::string law_min(const std::map<std::string, double>& by_law) {
  return std::min_element(by_law.begin(), by_law.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
}

std::map<std::string, double> per_law(const std::map<std::string, ClosedLoopMetrics>& loop, double ClosedLoopMetrics::*member) {
  std::map<std::string, double> out;
  for (const auto& [law, m] : loop) out[law] = m.*member;
  return out;
}

// A claim on the closed loop, checked at the shipped values and, when the identification
// ran, at the identified ones.
Claim loop_claim(std::string claim, std::string rule, const LoopCheck& check, const Reproduction& rep) {
  Claim c{std::move(claim), std::move(rule), "", "", false, {}};
  c.holds = check(rep.closed_loop, c.measured);
  if (!rep.identified_loop.empty()) c.holds_identified = check(rep.identified_loop, c.measured_identified);
  return c;
}

bool converges_fastest(const std::map<std::string, ClosedLoopMetrics>& loop, std::string& measured) {
  const auto pend = per_law(loop, &ClosedLoopMetrics::settling_time_x1), cart = per_law(loop, &ClosedLoopMetrics::settling_time_x3);
  measured = "fastest pendulum: " + law_min(pend) + " (" + fmt(pend.at(law_min(pend))) + " s), fastest cart: " + law_min(cart) +
             " (" + fmt(cart.at(law_min(cart))) + " s); PDPRL " + fmt(pend.at("pdprl")) + " / " + fmt(cart.at("pdprl")) + " s";
  return law_min(pend) == "pdprl" && law_min(cart) == "pdprl";
}

bool times_as_printed(const std::map<std::string, ClosedLoopMetrics>& loop, std::string& measured) {
  double worst = 0.0;
  std::string all;
  for (const auto& row : kSection321) {
    const ClosedLoopMetrics& m = loop.at(std::string(to_string(row.law)));
    worst = std::max({worst, std::abs(m.settling_time_x1 - row.pendulum), std::abs(m.settling_time_x3 - row.cart)});
    all += (all.empty() ? "" : ", ") + std::string(to_string(row.law)) + " " + fmt(m.settling_time_x1, "%.2f") + "/" +
           fmt(m.settling_time_x3, "%.2f");
  }
  measured = all + " s; largest error " + fmt(worst) + " s";
  return worst <= 0.1;
}

// The claims of the paper, in the table's order, judged on what the sections measured.
std::vector<Claim> paper_claims(const Study& reaching, const Reproduction& rep) {
  std::vector<Claim> claims;
  {  // 1. PDPRL reaches fastest (Fig. 4).
    Claim c{"the PDPRL reaches the surface fastest (Fig. 4)", "exact T(s0) of the PDPRL below the FPRL's and the DPRL's at s0 = 1, 5, 50", "", "", true, {}};
    for (std::size_t i = 0; i < 3; ++i) {
      const double p = rep.fig4_exact.at("pdprl")[i], f = rep.fig4_exact.at("fprl")[i], d = rep.fig4_exact.at("dprl")[i];
      c.holds = c.holds && p < f && p < d;
      c.measured += (i ? "; " : "") + std::string("s0 = ") + fmt(kFig4Initial[i], "%g") + ": " + fmt(p) + " vs " + fmt(f) + ", " + fmt(d) + " s";
    }
    claims.push_back(c);
  }
  claims.push_back(loop_claim("the PDPRL converges fastest in the closed loop (Section 3.2.1)",
                              "PDPRL's pendulum and cart settling times the least of the three laws", converges_fastest, rep));
  const double Ts = reaching.simulation.Ts;
  claims.push_back(loop_claim("the PDPRL reduces chattering (Section 3.2.1)",
                              "total variation of u of the PDPRL the least of the three laws",
                              [Ts](const std::map<std::string, ClosedLoopMetrics>& loop, std::string& measured) {
                                const auto tv = per_law(loop, &ClosedLoopMetrics::chattering_tv);
                                measured = "TV of u: PDPRL " + fmt(tv.at("pdprl")) + ", FPRL " + fmt(tv.at("fprl")) +
                                           ", DPRL " + fmt(tv.at("dprl")) + " (Ts = " + fmt(Ts) + " s)";
                                return law_min(tv) == "pdprl";
                              },
                              rep));
  claims.push_back(loop_claim("convergence times 6.2-6.9 s (pendulum/cart: PDPRL 6.2/6.5, FPRL 6.5/6.7, DPRL 6.4/6.9 s)",
                              "each of the six settling times within 0.1 s of the printed one (the printing resolution)",
                              times_as_printed, rep));
  const double x1_initial = std::abs(rep.x1_initial);
  claims.push_back(loop_claim("minor overshoot (Section 3.2.1)", "overshoot of x1 past 0 at most 10 % of |x1(0)| for every law",
                              [x1_initial](const std::map<std::string, ClosedLoopMetrics>& loop, std::string& measured) {
                                double worst = 0.0;
                                std::string law;
                                for (const auto& [name, m] : loop)
                                  if (m.overshoot_x1 / x1_initial > worst) {
                                    worst = m.overshoot_x1 / x1_initial;
                                    law = name;
                                  }
                                measured = "largest pendulum overshoot " + fmt(100.0 * worst, "%.3g") + " % of |x1(0)| (" + law + ")";
                                return worst <= 0.10;
                              },
                              rep));
  {  // 5. Observer estimates d accurately.
    Claim c{"the super-twisting observer estimates d accurately (Section 3.2.2, Fig. 10)",
            "RMS of d - d_hat over the second half at most 5 % of the RMS of d (standard super-twisting form; the "
            "printed (26) shown beside)",
            "", "", false, {}};
    const double standard = rep.observer_rms / rep.d_rms, printed = rep.printed_observer_rms / rep.d_rms;
    c.holds = standard <= 0.05;
    c.measured = "standard form " + fmt(100.0 * standard, "%.3g") + " % of RMS d; (26) as printed " +
                 fmt(100.0 * printed, "%.3g") + " % (" + (printed <= 0.05 ? "also holds" : "fails: its error dynamics do not converge") + ")";
    claims.push_back(c);
  }
  if (rep.tuned_laws.size() == 3) {  // 7. The PDPRL is the better law, once each is tuned.
    Claim c{"the PDPRL is the better law (its central claim), each law tuned under the same budget and requirements",
            "the tuned PDPRL meets the requirements and has the least cost J on the held-out set", "", "", false, {}};
    std::string best;
    for (const auto& [law, v] : rep.tuned_laws)
      if (best.empty() || v.first < rep.tuned_laws.at(best).first) best = law;
    c.holds = best == "pdprl" && rep.tuned_laws.at("pdprl").second;
    c.measured = "held-out cost: FPRL " + fmt(rep.tuned_laws.at("fprl").first) + ", DPRL " + fmt(rep.tuned_laws.at("dprl").first) +
                 ", PDPRL " + fmt(rep.tuned_laws.at("pdprl").first) + " (least: " + best + ")";
    claims.push_back(c);
  }
  {  // 6. Fixed-time bound (22).
    Claim c{"the reaching time is bounded by (22) whatever s0 (fixed time, Section 2.1.2)",
            "sup over s0 of the PDPRL's exact T(s0) below (22) as printed", "", "", false, {}};
    c.holds = rep.sup_pdprl < rep.printed_22;
    c.measured = "sup T = " + fmt(rep.sup_pdprl) + " s; (22) as printed " + fmt(rep.printed_22) + " s (" +
                 fmt(rep.printed_22 / rep.sup_pdprl, "%.3g") + "x the supremum: a valid but loose bound, its terms garbled, "
                 "docs/corrections.md), corrected (22) " + fmt(rep.corrected_22) + " s";
    claims.push_back(c);
  }
  return claims;
}

// The claims table (markdown) and result["claims"].
void claims_section(const Study& reaching, Reproduction& rep) {
  const std::vector<Claim> claims = paper_claims(reaching, rep);
  const bool identified = !rep.identified_loop.empty();
  std::string md = "## The paper's claims\n\nEach claim is judged by the rule in its row, on the numbers of the sections "
                   "below (with the paper's gains and the shipped γ1, γ2, p, φs";
  md += identified ? "; the last columns at the identified γ1, γ2, p, φs, where the claim depends on them).\n\n"
                   : ").\n\n";
  md += identified ? "| claim | rule | measured | verdict | measured at the identified values | verdict |\n|---|---|---|---|---|---|\n"
                   : "| claim | rule | measured | verdict |\n|---|---|---|---|\n";
  nlohmann::json cj = nlohmann::json::array();
  for (const Claim& c : claims) {
    const std::string verdict = c.holds ? "reproduced" : "not reproduced";
    // A '|' inside a cell (|x1(0)|) is escaped, or it would split the cell.
    const auto cell = [](std::string text) {
      for (std::size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2) text.insert(at, "\\");
      return text;
    };
    md += "| " + cell(c.claim) + " | " + cell(c.rule) + " | " + cell(c.measured) + " | **" + verdict + "** |";
    if (identified)
      md += " " + cell(c.holds_identified ? c.measured_identified : std::string("(does not depend on them)")) + " | " +
            (c.holds_identified ? std::string("**") + (*c.holds_identified ? "reproduced" : "not reproduced") + "**" : std::string("-")) + " |";
    md += "\n";
    nlohmann::json j = {{"claim", c.claim}, {"rule", c.rule}, {"measured", c.measured}, {"reproduced", c.holds}};
    if (c.holds_identified) j["reproduced_at_identified_values"] = *c.holds_identified;
    cj.push_back(j);
  }
  rep.result["claims"] = cj;
  rep.md += md + "\n";
}

}  // namespace

SettlingIdentificationSettings default_paper_identification() {
  SettlingIdentificationSettings s;
  s.parameters = {{"gamma1", 1.01, 1.99, false}, {"gamma2", 1.01, 1.99, false}, {"p", 0.05, 0.95, false}, {"phi_s", 0.2, 20.0, true}};
  s.global_evaluations = 1500;
  s.starts = 24;
  s.local_searches = 4;
  s.local_evaluations = 200;
  return s;
}

nlohmann::json write_paper_reproduction(const ReproductionInputs& in, const std::filesystem::path& out) {
  // Read every study first: a refused study writes nothing.
  const Study reaching = load_study(in.reaching_study);
  const Study pendulum = load_study(in.pendulum_study);
  const Study disturbed = load_study(in.disturbed_study);

  Reproduction r;
  std::string header = "# smctune: reproduction of the paper's simulations\n\n";
  header += "Sliding Mode Control of Underactuated Nonlinear Systems Based on Piecewise Double Power Reaching Law: "
            "its Fig. 4, Section 3.2.1 and Section 3.2.2 regenerated, each claim judged. Regenerate with `smctune "
            "reproduce` (studies `" + in.reaching_study.string() + "`, `" + in.pendulum_study.string() + "`, `" +
            in.disturbed_study.string() + "`). smctune " SMCTUNE_VERSION ".\n\n";

  reproduce_fig4(reaching, r);
  reproduce_section_3_2_1(pendulum, r);
  reproduce_section_3_2_2(disturbed, r);
  chattering_section(pendulum, r);
  if (in.identify) identify_surface_parameters(pendulum, in.identification, r);
  if (!in.comparison_results.empty()) tuned_comparison_section(in.comparison_results, r);
  const FixedTimeBound bound = fixed_time_bound(make_piecewise_double_power_law(reaching.controller.gains));
  r.printed_22 = bound.printed_22;
  r.corrected_22 = bound.corrected_22;
  r.sup_pdprl = r.fig4_sup["pdprl"];
  const std::string body = r.md;
  r.md.clear();
  claims_section(reaching, r);
  r.md = header + r.md + body;

  for (const auto& [path, content] : r.files) write_file_atomic(out / path, content);
  render_gnuplot(out / "reaching.gp", reaching_plot_script());
  render_gnuplot(out / "pendulum" / "trajectories.gp", trajectory_plot_script(r.pendulum_laws, "trajectories", "Section 3.2.1 (d = 0)"));
  render_gnuplot(out / "observer" / "observer.gp", observer_plot_script());
  write_file_atomic(out / "reproduce.json", r.result.dump(2) + "\n");
  write_file_atomic(out / "report.md", r.md);
  write_file_atomic(out / "report.html", markdown_to_html(r.md, out, "smctune: reproduction of the paper's simulations"));
  return r.result;
}

}  // namespace smctune
