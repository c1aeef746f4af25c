#include "report/pareto_report.hpp"

#include <cstdio>

#include "report/atomic_file.hpp"
#include "report/gnuplot.hpp"
#include "report/tune_report.hpp"
#include "sim/controller_parameters.hpp"
#include "util/number_text.hpp"
#include "util/upper_case.hpp"

namespace smctune {
namespace {

nlohmann::json margins_json(const std::vector<std::string>& labels, const std::vector<double>& g) {
  nlohmann::json m = nlohmann::json::object();
  for (std::size_t i = 0; i < labels.size() && i < g.size(); ++i) m[labels[i]] = -g[i];
  return m;
}

nlohmann::json heldout_json(const ParetoResult& r, const HeldoutValues& h) {
  return {{"speed", h.objectives[0]},
          {"chattering", h.objectives[1]},
          {"feasible", h.feasible()},
          {"violation", h.violation},
          {"margins", margins_json(r.limit_labels, h.g)}};
}

const ParetoSample& sample_of(const ParetoResult& r, const LawFront::Member& m) {
  return r.runs[m.run].samples[r.runs[m.run].front[m.point].sample];
}

nlohmann::json run_json(const ParetoResult& r, const ParetoRun& run) {
  nlohmann::json front = nlohmann::json::array();
  for (const ParetoFrontPoint& fp : run.front) {
    const ParetoSample& s = run.samples[fp.sample];
    nlohmann::json p = {{"evaluation", s.index},         {"speed", s.objectives[0]},
                        {"chattering", s.objectives[1]}, {"feasible", s.feasible()},
                        {"violation", s.violation},      {"margins", margins_json(r.limit_labels, s.g)},
                        {"knee", fp.knee},               {"on_law_front", fp.on_law_front},
                        {"gains", controller_gains_json(fp.gains)}};
    if (fp.heldout) p["heldout"] = heldout_json(r, *fp.heldout);
    front.push_back(p);
  }
  nlohmann::json curve = nlohmann::json::array();
  for (const auto& c : run.curve) curve.push_back({c.evaluations, c.hypervolume});
  return {{"law", to_string(run.law)},
          {"method", to_string(run.method)},
          {"seed", run.seed},
          {"parameters", run.parameters},
          {"evaluations", run.samples.size()},
          {"feasible_evaluations", run.feasible},
          {"front_size", run.front.size()},
          {"hypervolume", run.hypervolume},
          {"hypervolume_curve", curve},
          {"front", front}};
}

nlohmann::json law_json(const ParetoResult& r, const LawFront& lf) {
  nlohmann::json front = nlohmann::json::array();
  for (const auto& m : lf.points) {
    const ParetoSample& s = sample_of(r, m);
    front.push_back({{"method", to_string(r.runs[m.run].method)},
                     {"evaluation", s.index},
                     {"speed", s.objectives[0]},
                     {"chattering", s.objectives[1]}});
  }
  nlohmann::json paper = {{"speed", lf.paper.objectives[0]},
                          {"chattering", lf.paper.objectives[1]},
                          {"feasible", lf.paper.violation <= 0.0},
                          {"violation", lf.paper.violation},
                          {"margins", margins_json(r.limit_labels, lf.paper.g)},
                          {"gains", controller_gains_json(lf.paper.gains)}};
  if (lf.paper.heldout) paper["heldout"] = heldout_json(r, *lf.paper.heldout);
  nlohmann::json j = {{"law", to_string(lf.law)},
                      {"hypervolume", lf.hypervolume},
                      {"front_size", lf.points.size()},
                      {"front", front},
                      {"paper", paper}};
  if (!lf.points.empty()) j["knee"] = front[lf.knee];
  return j;
}

std::string gain_header() {
  std::string h;
  for (auto name : tunable_controller_parameters()) h += "," + std::string(name);
  return h;
}

std::string gain_row(const ControllerSpec& c) {
  std::string row;
  for (auto name : tunable_controller_parameters()) row += "," + number_text(controller_parameter(c, name));
  return row;
}

std::string pareto_csv(const ParetoResult& r) {
  std::string csv = "law,method,evaluation,speed,chattering,feasible,violation";
  for (const auto& l : r.limit_labels) csv += ",margin " + l;
  csv += ",knee,on_law_front,heldout_speed,heldout_chattering,heldout_feasible,heldout_violation" + gain_header() + "\n";
  for (const ParetoRun& run : r.runs)
    for (const ParetoFrontPoint& fp : run.front) {
      const ParetoSample& s = run.samples[fp.sample];
      csv += std::string(to_string(run.law)) + "," + std::string(to_string(run.method)) + "," + std::to_string(s.index) +
             "," + number_text(s.objectives[0]) + "," + number_text(s.objectives[1]) + "," + (s.feasible() ? "1" : "0") + "," +
             number_text(s.violation);
      for (double g : s.g) csv += "," + number_text(-g);
      csv += std::string(",") + (fp.knee ? "1" : "0") + "," + (fp.on_law_front ? "1" : "0");
      if (fp.heldout)
        csv += "," + number_text(fp.heldout->objectives[0]) + "," + number_text(fp.heldout->objectives[1]) + "," +
               (fp.heldout->feasible() ? "1" : "0") + "," + number_text(fp.heldout->violation);
      else
        csv += ",,,,";
      csv += gain_row(fp.gains) + "\n";
    }
  return csv;
}

std::string paper_csv(const ParetoResult& r) {
  std::string csv = "law,speed,chattering,feasible,heldout_speed,heldout_chattering,heldout_feasible\n";
  for (const LawFront& lf : r.laws) {
    csv += std::string(to_string(lf.law)) + "," + number_text(lf.paper.objectives[0]) + "," + number_text(lf.paper.objectives[1]) +
           "," + (lf.paper.violation <= 0.0 ? "1" : "0");
    if (lf.paper.heldout)
      csv += "," + number_text(lf.paper.heldout->objectives[0]) + "," + number_text(lf.paper.heldout->objectives[1]) + "," +
             (lf.paper.heldout->feasible() ? "1" : "0");
    else
      csv += ",,,";
    csv += "\n";
  }
  return csv;
}

std::string hypervolume_csv(const ParetoResult& r) {
  std::string csv = "law,method,evaluations,hypervolume\n";
  for (const ParetoRun& run : r.runs)
    for (const auto& c : run.curve)
      csv += std::string(to_string(run.law)) + "," + std::string(to_string(run.method)) + "," +
             std::to_string(c.evaluations) + "," + number_text(c.hypervolume) + "\n";
  return csv;
}

// Blocks separated by two blank lines (gnuplot `index`): one per law's front; then the
// paper's points, one block per law.
std::string fronts_dat(const ParetoResult& r) {
  std::string dat;
  for (const LawFront& lf : r.laws) {
    dat += "# " + std::string(to_string(lf.law)) + " front: speed chattering\n";
    for (const auto& m : lf.points) {
      const ParetoSample& s = sample_of(r, m);
      dat += number_text(s.objectives[0]) + " " + number_text(s.objectives[1]) + "\n";
    }
    if (lf.points.empty()) dat += "NaN NaN\n";
    dat += "\n\n";
  }
  for (const LawFront& lf : r.laws)
    dat += "# " + std::string(to_string(lf.law)) + " paper gains\n" + number_text(lf.paper.objectives[0]) + " " +
           number_text(lf.paper.objectives[1]) + "\n\n\n";
  return dat;
}

std::string hypervolume_dat(const ParetoResult& r) {
  std::string dat;
  for (const ParetoRun& run : r.runs) {
    dat += "# " + std::string(to_string(run.law)) + " " + std::string(to_string(run.method)) + "\n";
    for (const auto& c : run.curve) dat += std::to_string(c.evaluations) + " " + number_text(c.hypervolume) + "\n";
    dat += "\n\n";
  }
  return dat;
}

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::string fronts_script(const ParetoResult& r) {
  std::string plot;
  const std::size_t L = r.laws.size();
  for (std::size_t i = 0; i < L; ++i) {
    const std::string law = upper_case(to_string(r.laws[i].law));
    char b[512];
    std::snprintf(b, sizeof b,
                  "%s'pareto_fronts.dat' index %zu using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb '%s' title '%s "
                  "tuned front (hv %.3f)', '' index %zu using 1:2 with points pt 5 ps 2.2 lc rgb '%s' title '%s paper gains'",
                  i ? ", " : "", i, kColours[i % 6], law.c_str(), r.laws[i].hypervolume, L + i, kColours[i % 6], law.c_str());
    plot += b;
  }
  const std::string body =
      "set grid\nset key outside right top\nset logscale y\n"
      "set xlabel " + gnuplot_quote("mean " + r.settings.speed + " over the tuning set") + "\nset ylabel " +
      gnuplot_quote("mean " + r.settings.chattering + " over the tuning set (log)") + "\n" +
      "set title " + gnuplot_quote("Speed versus chattering, feasible non-dominated points of every method, per law") +
      "\nplot " + plot + "\n";
  return png_and_svg_script("pareto", 1100, 650, body);
}

std::string hypervolume_script(const ParetoResult& r) {
  const std::size_t L = r.laws.size();
  std::string body = "set grid\nset multiplot layout 1," + std::to_string(L) +
                     " title 'Hypervolume (reference box normalised) against evaluations'\n"
                     "set xlabel 'evaluations'\nset ylabel 'hypervolume'\nset key bottom right\nset yrange [0:*]\n";
  for (std::size_t i = 0; i < L; ++i) {
    body += "set title '" + upper_case(to_string(r.laws[i].law)) + "'\nplot ";
    bool first = true;
    for (std::size_t k = 0; k < r.runs.size(); ++k) {
      if (r.runs[k].law != r.laws[i].law) continue;
      const std::size_t m = static_cast<std::size_t>(r.runs[k].method);
      body += std::string(first ? "" : ", ") + "'hypervolume.dat' index " + std::to_string(k) +
              " using 1:2 with lines lw 2 lc rgb '" + kColours[m % 6] + "' title '" + std::string(to_string(r.runs[k].method)) + "'";
      first = false;
    }
    if (first) body += "NaN notitle";
    body += "\n";
  }
  body += "unset multiplot\n";
  return png_and_svg_script("hypervolume", 1500, 500, body);
}

}  // namespace

std::string pareto_verdict_text(const ParetoVerdict& v) {
  if (v.outcome == VerdictOutcome::not_assessed)
    return "the claim needs the PDPRL and at least one other law in [pareto].laws";
  const auto percent = [](double share) {
    char b[32];
    std::snprintf(b, sizeof b, "%.0f %%", 100.0 * share);
    return std::string(b);
  };
  std::string text = v.outcome == VerdictOutcome::supported ? "PDPRL's tuned front beats every other law's"
                     : v.outcome == VerdictOutcome::refuted ? "another law's tuned front beats PDPRL's"
                                                            : "no law's tuned front beats the others on both hypervolume and dominance";
  for (const LawComparison& c : v.against) {
    const std::string law = upper_case(to_string(c.law));
    char b[256];
    std::snprintf(b, sizeof b, "; against %s: hypervolume %.4f vs %.4f, %s of %s's front dominated by PDPRL's, %s of PDPRL's by %s's",
                  law.c_str(), c.pdprl_hypervolume, c.hypervolume, percent(c.dominated_by_pdprl).c_str(), law.c_str(),
                  percent(c.dominating_pdprl).c_str(), law.c_str());
    text += b;
  }
  if (!v.segments.empty()) {
    text += "; lowest chattering for a given speed (all-law front):";
    for (std::size_t i = 0; i < v.segments.size(); ++i) {
      char b[160];
      std::snprintf(b, sizeof b, "%s %s on speed %.4g..%.4g (%zu points)", i ? "," : "",
                    upper_case(to_string(v.segments[i].law)).c_str(), v.segments[i].speed_from, v.segments[i].speed_to,
                    v.segments[i].points);
      text += b;
    }
  }
  return text;
}

nlohmann::json pareto_json(const ParetoResult& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const ParetoRun& run : r.runs) runs.push_back(run_json(r, run));
  nlohmann::json laws = nlohmann::json::array();
  for (const LawFront& lf : r.laws) laws.push_back(law_json(r, lf));
  nlohmann::json limits = nlohmann::json::array();
  for (std::size_t i = 0; i < r.limits.size(); ++i) {
    nlohmann::json l = {{"label", r.limit_labels[i]}, {"limit", r.limits[i].limit}};
    if (i < r.heldout_limits.size()) l["heldout_limit"] = r.heldout_limits[i].limit;
    limits.push_back(l);
  }
  nlohmann::json shares = nlohmann::json::object();
  for (std::size_t i = 0; i < r.laws.size(); ++i) {
    nlohmann::json row = nlohmann::json::object();
    for (std::size_t j = 0; j < r.laws.size(); ++j)
      if (i != j) row[std::string(to_string(r.laws[j].law))] = r.dominated_share[i][j];
    shares[std::string(to_string(r.laws[i].law))] = row;
  }
  nlohmann::json segments = nlohmann::json::array();
  for (const auto& s : r.segments)
    segments.push_back({{"law", to_string(s.law)}, {"speed_from", s.speed_from}, {"speed_to", s.speed_to}, {"points", s.points}});
  nlohmann::json methods = nlohmann::json::array(), law_names = nlohmann::json::array();
  for (auto m : r.settings.methods) methods.push_back(to_string(m));
  for (auto l : r.settings.laws) law_names.push_back(to_string(l));
  return {{"study", r.study},
          {"seed", r.seed},
          {"speed", r.settings.speed},
          {"chattering", r.settings.chattering},
          {"reference", {(*r.settings.reference)[0], (*r.settings.reference)[1]}},
          {"settings",
           {{"laws", law_names},
            {"methods", methods},
            {"budget", r.settings.budget},
            {"population", r.settings.population},
            {"epsilon_points", r.settings.epsilon_points},
            {"epsilon_margin", r.settings.epsilon_margin},
            {"weights", r.settings.weights}}},
          {"requirements", {{"baseline", "the paper's PDPRL gains on each set"}, {"limits", limits}}},
          {"interrupted", r.interrupted},
          {"runs", runs},
          {"laws", laws},
          {"dominated_share", shares},
          {"segments", segments},
          {"verdict",
           {{"claim", "the PDPRL beats FPRL and DPRL once each is tuned"},
            {"outcome", to_string(r.verdict.outcome)},
            {"text", pareto_verdict_text(r.verdict)}}}};
}

nlohmann::json write_pareto_result(const std::filesystem::path& directory, const ParetoResult& r) {
  const nlohmann::json doc = pareto_json(r);
  write_file_atomic(directory / "pareto.csv", pareto_csv(r));
  write_file_atomic(directory / "pareto_paper.csv", paper_csv(r));
  write_file_atomic(directory / "hypervolume.csv", hypervolume_csv(r));
  write_file_atomic(directory / "pareto_fronts.dat", fronts_dat(r));
  write_file_atomic(directory / "hypervolume.dat", hypervolume_dat(r));
  write_file_atomic(directory / "pareto.json", doc.dump(2) + "\n");
  render_gnuplot(directory / "pareto.gp", fronts_script(r));
  render_gnuplot(directory / "hypervolume.gp", hypervolume_script(r));
  return doc;
}

}  // namespace smctune
