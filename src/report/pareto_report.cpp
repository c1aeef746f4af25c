#include "report/pareto_report.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "report/atomic_file.hpp"
#include "report/gnuplot.hpp"
#include "report/tune_report.hpp"

namespace smctune {
namespace {

std::string pareto_plot_script(const std::string& speed, const std::string& chattering) {
  std::string body =
      "set datafile separator ','\nset grid\nset key top right\n"
      "set xlabel " + gnuplot_quote("mean " + speed + " over the tuning set") + "\nset ylabel " +
      gnuplot_quote("mean " + chattering + " over the tuning set") + "\n"
      "set title 'Speed versus chattering: tuned gains for each weight, and the paper''s gains'\n"
      "plot 'pareto.csv' using 3:4 with points pt 7 ps 1.5 title 'tuned (weighted sum)', "
      "'' using ($6 > 0 ? $3 : 1/0):4 with lines lw 1.5 title 'non-dominated front', "
      "'pareto_baseline.csv' using 1:2 with points pt 5 ps 2 title 'paper gains'\n";
  return png_and_svg_script("pareto", 900, 650, body);
}

std::string pareto_csv(const ParetoResult& r) {
  std::string csv = "weight,directory,speed,chattering,heldout_speed,non_dominated\n";
  // Sorted by speed so that the front draws as a line.
  std::vector<std::size_t> order(r.points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r.points[a].speed < r.points[b].speed; });
  for (std::size_t i : order) {
    const ParetoPoint& p = r.points[i];
    char line[256];
    std::snprintf(line, sizeof line, "%.17g,%s,%.17g,%.17g,%.17g,%d\n", p.weight, p.directory.c_str(), p.speed,
                  p.chattering, p.heldout_speed.value_or(0.0), p.non_dominated ? 1 : 0);
    csv += line;
  }
  return csv;
}

}  // namespace

nlohmann::json pareto_json(const ParetoResult& r) {
  nlohmann::json points = nlohmann::json::array();
  for (const ParetoPoint& p : r.points) {
    nlohmann::json j = {{"weight", p.weight},   {"directory", p.directory},
                        {"speed", p.speed},     {"chattering", p.chattering},
                        {"gains", controller_gains_json(p.gains)}, {"termination", p.termination.text()},
                        {"non_dominated", p.non_dominated}};
    if (p.heldout_speed) {
      j["heldout_speed"] = *p.heldout_speed;
      j["heldout_chattering"] = *p.heldout_chattering;
    }
    points.push_back(j);
  }
  return {{"study", r.study},
          {"seed", r.seed},
          {"speed", r.speed},
          {"chattering", r.chattering},
          {"baseline", {{"speed", r.baseline_speed}, {"chattering", r.baseline_chattering}}},
          {"points", points}};
}

nlohmann::json write_pareto_result(const std::filesystem::path& directory, const ParetoResult& r) {
  char base_line[128];
  std::snprintf(base_line, sizeof base_line, "speed,chattering\n%.17g,%.17g\n", r.baseline_speed, r.baseline_chattering);
  const nlohmann::json doc = pareto_json(r);
  write_file_atomic(directory / "pareto.csv", pareto_csv(r));
  write_file_atomic(directory / "pareto_baseline.csv", base_line);
  write_file_atomic(directory / "pareto.json", doc.dump(2) + "\n");
  render_gnuplot(directory / "pareto.gp", pareto_plot_script(r.speed, r.chattering));
  return doc;
}

}  // namespace smctune
