#include "report/simulation_report.hpp"

#include <cstdio>

#include "report/gnuplot.hpp"
#include "util/angle_units.hpp"

namespace smctune {

nlohmann::json simulation_to_json(const ClosedLoopSpec& spec, const SimulationResult& r) {
  const ClosedLoopMetrics& m = r.metrics;
  nlohmann::json metrics = {
      {"settling_time_x1", m.settling_time_x1}, {"settling_time_x3", m.settling_time_x3},
      {"overshoot_x1", m.overshoot_x1},         {"chattering_tv", m.chattering_tv},
      {"chattering_energy", m.chattering_energy}, {"effort", m.effort},
      {"max_abs_u", m.max_abs_u},
      {"first_reaching_time_s1", m.first_reaching_time_s1},
      {"sustained_reaching_time_s1", m.sustained_reaching_time_s1},
      {"final_abs_x3", m.final_abs_x3},         {"peak_abs_x3", m.peak_abs_x3},
      {"Ts", spec.options.Ts},  // the chattering figures depend on it
  };
  if (spec.controller.observer != ObserverKind::none) metrics["observer_rms_error"] = m.observer_rms_error;
  return {
      {"law", to_string(spec.controller.law)},
      {"observer", to_string(spec.controller.observer)},
      {"zdot", to_string(spec.controller.zdot)},
      {"status", to_string(r.status)},
      {"t_end", r.t_end},
      {"final_state", {r.final_state[0], r.final_state[1], r.final_state[2], r.final_state[3]}},
      {"metrics", metrics},
  };
}

std::string trajectory_csv(const std::vector<Sample>& trajectory) {
  std::string out = "t,x1,x2,x3,x4,u,s1,s2,z,d,d_hat\n";
  char line[512];
  for (const Sample& s : trajectory) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.t,
                  s.x[0], s.x[1], s.x[2], s.x[3], s.u, s.s1, s.s2, s.z, s.d, s.d_hat);
    out += line;
  }
  return out;
}

std::string trajectory_plot_script(const std::vector<std::string>& laws, const std::string& stem,
                                   const std::string& title, std::string_view x3_unit) {
  const auto plot_column = [&](int column, double scale) {
    std::string cmd = "plot ";
    for (std::size_t i = 0; i < laws.size(); ++i) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s'trajectory_%s.csv' using 1:($%d*%g) with lines lw 1.5 title '%s'",
                    i ? ", " : "", laws[i].c_str(), column, scale, laws[i].c_str());
      cmd += buf;
    }
    return cmd + "\n";
  };
  std::string body;
  body += "set datafile separator ','\nset key autotitle columnhead\nset grid\nset xlabel 't (s)'\n";
  body += "set multiplot layout 2,2 title " + gnuplot_quote(title) + "\n";
  body += "set ylabel 'x1 (deg)'\n" + plot_column(2, degrees_per_radian);
  body += "set ylabel 'x3 (" + std::string(x3_unit) + ")'\n" + plot_column(4, 1.0);
  body += "set ylabel 'u'\n" + plot_column(6, 1.0);
  body += "set ylabel 's1'\n" + plot_column(7, 1.0);
  body += "unset multiplot\n";
  return png_and_svg_script(stem, 1200, 800, body);
}

}  // namespace smctune
