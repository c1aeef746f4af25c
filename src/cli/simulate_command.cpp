// smctune simulate STUDY [--law L]... [--set name=value]... [--json] [--out DIR]
//                        [--trajectory] [--plot]
// Simulates the study's closed loop once per law; prints status, final state and the
// metrics of objectives/closed_loop_metrics.hpp, writes <out>/simulate.json (the runs and
// a "provenance" object: study files and their hashes, overrides, seed, versions), and with
// --trajectory the decimated trajectories (trajectory_<law>.csv), with --plot a figure.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "report/atomic_file.hpp"
#include "report/gnuplot.hpp"
#include "report/simulation_report.hpp"
#include "sim/plant_registry.hpp"
#include "util/study_error.hpp"

namespace smctune::cli {
namespace {

struct SimulateOptions {
  CommonOptions common;
  std::vector<std::string> laws;
  bool trajectory = false;
  bool plot = false;
};

void run_simulate(const SimulateOptions& o) {
  Study study = load_study_with_overrides(o.common);
  std::vector<LawKind> laws = study.laws;
  if (!o.laws.empty()) {
    laws.clear();
    for (const auto& l : o.laws) laws.push_back(*parse_law_kind(l));
    Study check = study;
    check.laws = laws;
    validate_study(check);  // e.g. --law pdprl needs the continuity constraint
  }
  // A trajectory every 10 ms unless the study sets trajectory_every.
  if ((o.trajectory || o.plot) && study.simulation.record_every == 0)
    study.simulation.record_every = std::max(1, static_cast<int>(std::lround(0.01 / study.simulation.Ts)));

  nlohmann::json all = nlohmann::json::array();
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> names;
  for (LawKind law : laws) {
    const ClosedLoopSpec spec = study.closed_loop(law);
    const SimulationResult result = simulate(spec);
    all.push_back(simulation_to_json(spec, result));
    const std::string name(to_string(law));
    names.push_back(name);
    if (o.trajectory || o.plot) files.emplace_back("trajectory_" + name + ".csv", trajectory_csv(result.trajectory));
  }
  const std::string out = output_directory(o.common, study);
  nlohmann::json document = {{"study", study.name}, {"seed", study.seed}, {"runs", all}};
  document["provenance"] = run_provenance(o.common, study);
  // One result set: staged beside `out`, then put in place whole (report/atomic_file.hpp).
  ResultFolder folder(out);
  const std::filesystem::path& staging = folder.staging();
  write_file_atomic(staging / "simulate.json", document.dump(2) + "\n");
  for (const auto& [file, content] : files) write_file_atomic(staging / file, content);
  bool plotted = false;
  if (o.plot) plotted = render_gnuplot(staging / "trajectories.gp", trajectory_plot_script(names, "trajectories", study.name,
                                                                                   registered_plant(study.plant.type).coordinates[1].unit));
  folder.commit({"simulate.json"});

  if (o.common.json) {
    std::cout << all.dump(2) << '\n';
    return;
  }
  std::printf("study %s (%s): Ts = %g s, substeps = %d, horizon = %g s, observer = %s, zdot = %s\n",
              study.name.c_str(), study.source.string().c_str(), study.simulation.Ts, study.simulation.substeps,
              study.simulation.horizon, std::string(to_string(study.controller.observer)).c_str(),
              std::string(to_string(study.controller.zdot)).c_str());
  for (const auto& run : all) {
    const auto& m = run["metrics"];
    const auto& x = run["final_state"];
    std::printf("\n%-6s status %s (t_end %.4g s)\n", run["law"].get<std::string>().c_str(),
                run["status"].get<std::string>().c_str(), run["t_end"].get<double>());
    std::printf("  final_state        [%.6g, %.6g, %.6g, %.6g]\n", x[0].get<double>(), x[1].get<double>(),
                x[2].get<double>(), x[3].get<double>());
    for (const auto& [key, value] : m.items()) std::printf("  %-18s %.6g\n", key.c_str(), value.get<double>());
  }
  std::printf("\nwrote %s/simulate.json%s%s\n", out.c_str(), files.empty() ? "" : " and trajectory_<law>.csv",
              plotted ? " and trajectories.png/.svg" : (o.plot ? " (gnuplot unavailable: no figure)" : ""));
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "simulate the study's closed loop for each law");
  add_common_options(*cmd, options->common);
  cmd->add_option("--law", options->laws, "restrict to these laws")->check(CLI::IsMember(law_kind_names()));
  cmd->add_flag("--trajectory", options->trajectory, "write decimated trajectories (trajectory_<law>.csv)");
  cmd->add_flag("--plot", options->plot, "draw the trajectories with gnuplot (implies --trajectory)");
  cmd->callback([options] { run_simulate(*options); });
}

}  // namespace smctune::cli
