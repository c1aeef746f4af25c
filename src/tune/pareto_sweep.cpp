#include "tune/pareto_sweep.hpp"

#include <cmath>
#include <cstdio>

#include "objectives/objective_catalog.hpp"
#include "report/atomic_file.hpp"
#include "report/gnuplot.hpp"
#include "study/section_input.hpp"
#include "study/study_error.hpp"

namespace smctune {
namespace {

using section_input::node_text;
using section_input::refuse;
using section_input::where;

bool is_objective(const std::string& name) {
  for (const auto& o : objective_catalog())
    if (o.name == name) return true;
  return false;
}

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

}  // namespace

ParetoSettings parse_pareto_settings(const toml::table& section, const std::string& origin) {
  ParetoSettings s;
  for (const auto& [k, v] : section) {
    const std::string key(k.str());
    const std::string at = where(origin, v);
    if (key == "speed" || key == "chattering") {
      const std::string name = section_input::require_string(v, origin, "pareto." + key);
      if (!is_objective(name)) refuse(at, "pareto." + key, "an objective name of objectives/objective_catalog", node_text(v));
      (key == "speed" ? s.speed : s.chattering) = name;
    } else if (key == "weights") {
      const toml::array* list = v.as_array();
      if (!list || list->size() < 2) refuse(at, "pareto.weights", "an array of at least 2 numbers in [0, 1]", node_text(v));
      for (const auto& e : *list) {
        const double w = section_input::require_number(e, origin, "pareto.weights");
        if (!(w >= 0.0 && w <= 1.0)) refuse(where(origin, e), "pareto.weights", "0 <= weight <= 1", node_text(e));
        s.weights.push_back(w);
      }
    } else {
      refuse(at, "pareto." + key, "unknown key in [pareto] (known: speed, chattering, weights)", node_text(v));
    }
  }
  if (s.weights.empty()) refuse(where(origin, section), "pareto.weights", "required", "nothing");
  if (s.speed == s.chattering) refuse(where(origin, section), "pareto.chattering", "an objective other than speed", s.chattering);
  return s;
}

void validate_pareto_section(const toml::table& section, const std::string& origin) {
  (void)parse_pareto_settings(section, origin);
}

std::vector<std::size_t> non_dominated(const std::vector<std::pair<double, double>>& points) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < points.size() && !dominated; ++j) {
      if (j == i) continue;
      const auto& a = points[j];
      const auto& b = points[i];
      dominated = a.first <= b.first && a.second <= b.second && (a.first < b.first || a.second < b.second);
    }
    if (!dominated) front.push_back(i);
  }
  return front;
}

nlohmann::json pareto_sweep(const Study& study, const TuneStudyOptions& options) {
  const std::string origin = study.source.empty() ? std::string("study") : study.source.string();
  const toml::table* section = study.document["pareto"].as_table();
  if (!section) throw StudyError(origin + ": key 'pareto': rule `smctune pareto` needs a [pareto] section, got none");
  const ParetoSettings settings = parse_pareto_settings(*section, origin);
  if (!study.document["tune"].as_table())
    throw StudyError(origin + ": key 'tune': rule `smctune pareto` searches with the study's [tune] section, got none");

  nlohmann::json points = nlohmann::json::array();
  std::vector<std::pair<double, double>> coords;
  nlohmann::json baseline;
  for (std::size_t i = 0; i < settings.weights.size(); ++i) {
    const double w = settings.weights[i];
    Study weighted = study;
    toml::table terms;
    const auto term = [](double weight) {
      return toml::table{{"weight", weight}, {"aggregate", "mean"}, {"scale", "baseline"}};
    };
    terms.insert_or_assign(settings.speed, term(w));
    terms.insert_or_assign(settings.chattering, term(1.0 - w));
    if (!weighted.document["objective"].as_table()) weighted.document.insert_or_assign("objective", toml::table{});
    weighted.document["objective"].as_table()->insert_or_assign("terms", std::move(terms));
    TuneStudyOptions o = options;
    char dir[32];
    std::snprintf(dir, sizeof dir, "w_%02zu", i);
    o.out_dir = options.out_dir / dir;
    o.fingerprint_text = options.fingerprint_text + "\npareto weight " + std::to_string(w);
    const TuneStudyResult r = tune_study(weighted, o);
    const auto& tuned = r.document["tuning_set"]["aggregated"];
    const double speed = tuned[settings.speed]["mean"];
    const double chattering = tuned[settings.chattering]["mean"];
    coords.emplace_back(speed, chattering);
    nlohmann::json p = {{"weight", w}, {"directory", dir}, {"speed", speed}, {"chattering", chattering},
                        {"gains", r.document["gains"]}, {"termination", r.document["termination"]}};
    // Chattering figures depend on the sample period: state it beside them.
    if (tuned[settings.chattering].contains("Ts")) p["chattering_Ts"] = tuned[settings.chattering]["Ts"];
    if (r.document.contains("heldout_set")) {
      p["heldout_speed"] = r.document["heldout_set"]["aggregated"][settings.speed]["mean"];
      p["heldout_chattering"] = r.document["heldout_set"]["aggregated"][settings.chattering]["mean"];
    }
    points.push_back(p);
    if (baseline.is_null()) {
      const auto& b = r.document["baseline_tuning_set"]["aggregated"];
      baseline = {{"speed", b[settings.speed]["mean"]}, {"chattering", b[settings.chattering]["mean"]}};
    }
  }
  const std::vector<std::size_t> front = non_dominated(coords);
  for (std::size_t i = 0; i < points.size(); ++i)
    points[i]["non_dominated"] = std::find(front.begin(), front.end(), i) != front.end();

  std::string csv = "weight,directory,speed,chattering,heldout_speed,non_dominated\n";
  // Sorted by speed so that the front draws as a line.
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return coords[a].first < coords[b].first; });
  for (std::size_t i : order) {
    const auto& p = points[i];
    char line[256];
    std::snprintf(line, sizeof line, "%.17g,%s,%.17g,%.17g,%.17g,%d\n", p["weight"].get<double>(),
                  p["directory"].get<std::string>().c_str(), p["speed"].get<double>(), p["chattering"].get<double>(),
                  p.contains("heldout_speed") ? p["heldout_speed"].get<double>() : 0.0,
                  p["non_dominated"].get<bool>() ? 1 : 0);
    csv += line;
  }
  char base_line[128];
  std::snprintf(base_line, sizeof base_line, "speed,chattering\n%.17g,%.17g\n", baseline["speed"].get<double>(),
                baseline["chattering"].get<double>());
  nlohmann::json doc = {{"study", study.name}, {"seed", study.seed}, {"speed", settings.speed},
                        {"chattering", settings.chattering}, {"baseline", baseline}, {"points", points}};
  write_file_atomic(options.out_dir / "pareto.csv", csv);
  write_file_atomic(options.out_dir / "pareto_baseline.csv", base_line);
  write_file_atomic(options.out_dir / "pareto.json", doc.dump(2) + "\n");
  render_gnuplot(options.out_dir / "pareto.gp", pareto_plot_script(settings.speed, settings.chattering));
  return doc;
}

}  // namespace smctune
