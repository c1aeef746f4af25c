#include "report/paper_reproduction.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "report/atomic_file.hpp"
#include "report/gnuplot.hpp"
#include "report/simulation_report.hpp"
#include "sim/reaching_time.hpp"
#include "sim/rk4.hpp"
#include "study/study.hpp"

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
};

// Fig. 4 (Section 3.1): reaching times of s' = -R(s) from s0 = 1, 5, 50.
void reproduce_fig4(const Study& reaching, Reproduction& rep) {
  rep.md += "## Fig. 4: reaching time of s' = -R(s) (Section 3.1)\n\n";
  rep.md += "T(s0) = ∫0^s0 ds/R(s) by adaptive quadrature (exact) and by integrating s' = -R(s) (rk4); "
        "the paper's values are read off its curves.\n\n";
  rep.md += "| law | s0 | paper (s) | exact T (s) | simulated (s) | sup over s0 (s) |\n|---|---|---|---|---|---|\n";
  nlohmann::json fig4 = nlohmann::json::array();
  for (const auto& row : kFig4) {
    for (std::size_t i = 0; i < kFig4Initial.size(); ++i) {
      const ReachingTimeReport r = reaching_time_report(row.law, reaching.controller.gains, kFig4Initial[i]);
      fig4.push_back({{"law", to_string(row.law)}, {"s0", r.s0}, {"paper", row.times[i]}, {"exact", r.exact},
                      {"simulated", r.simulated}, {"sup", r.sup ? nlohmann::json(*r.sup) : nlohmann::json(nullptr)}});
      rep.md += "| " + std::string(to_string(row.law)) + " | " + fmt(r.s0) + " | " + fmt(row.times[i]) + " | " +
            fmt(r.exact) + " | " + fmt(r.simulated) + " | " + (r.sup ? fmt(*r.sup) : std::string("none (not fixed-time)")) +
            " |\n";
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
  rep.md += "| law | status | pendulum: paper (s) | pendulum: smctune (s) | cart: paper (s) | cart: smctune (s) | overshoot x1 | TV of u | max abs u |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json s321 = nlohmann::json::array();
  Study pendulum_run = pendulum;
  pendulum_run.simulation.record_every = std::max(1, static_cast<int>(std::lround(0.01 / pendulum.simulation.Ts)));
  for (const auto& row : kSection321) {
    const ClosedLoopSpec spec = pendulum_run.closed_loop(row.law);
    const SimulationResult r = simulate(spec);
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
      if (law == LawKind::pdprl)
        rep.files.emplace_back(std::string("observer/trajectory_") + std::string(to_string(kind)) + ".csv", trajectory_csv(r.trajectory));
      rep.md += "| " + std::string(to_string(law)) + " | " + std::string(to_string(kind)) + " | " +
            std::string(to_string(r.status)) + " | " + fmt(r.metrics.observer_rms_error) + " | " +
            fmt(r.metrics.settling_time_x1) + " | " + fmt(r.final_state[2]) + " |\n";
    }
  }
  rep.result["section_3_2_2"] = s322;
  rep.md += "\nThe observer error obeys x2_tilde' = d - d_hat whatever the controller does (u cancels), so its RMS "
        "error is the same for every law: a check of the implementation.\n\n![Fig. 10](observer/observer.png)\n";
}

}  // namespace

nlohmann::json write_paper_reproduction(const ReproductionInputs& in, const std::filesystem::path& out) {
  // Read every study first: a refused study writes nothing.
  const Study reaching = load_study(in.reaching_study);
  const Study pendulum = load_study(in.pendulum_study);
  const Study disturbed = load_study(in.disturbed_study);

  Reproduction r;
  r.md = "# smctune: reproduction of the paper's simulations\n\n";
  r.md += "Regenerate with `smctune reproduce` (studies `" + in.reaching_study.string() + "`, `" +
        in.pendulum_study.string() + "`, `" + in.disturbed_study.string() + "`). smctune " SMCTUNE_VERSION ".\n\n";

  reproduce_fig4(reaching, r);
  reproduce_section_3_2_1(pendulum, r);
  reproduce_section_3_2_2(disturbed, r);

  for (const auto& [path, content] : r.files) write_file_atomic(out / path, content);
  render_gnuplot(out / "reaching.gp", reaching_plot_script());
  render_gnuplot(out / "pendulum" / "trajectories.gp", trajectory_plot_script(r.pendulum_laws, "trajectories", "Section 3.2.1 (d = 0)"));
  render_gnuplot(out / "observer" / "observer.gp", observer_plot_script());
  write_file_atomic(out / "reproduce.json", r.result.dump(2) + "\n");
  write_file_atomic(out / "report.md", r.md);
  return r.result;
}

}  // namespace smctune
