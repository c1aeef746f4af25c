// smctune pareto STUDY [--set ...] [--threads N] [--seed S] [--quiet] [--json] [--out DIR]
// The speed-versus-chattering front: one tune per weight of the study's [pareto] table
// (src/tune/pareto_sweep.hpp) into <out>/w_<i>/, the front in pareto.json, pareto.csv
// and pareto.png/.svg.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include <tbb/global_control.h>

#include "cli/commands.hpp"
#include "tune/pareto_sweep.hpp"

namespace smctune::cli {
namespace {

struct ParetoOptions {
  CommonOptions common;
  std::string backend = "batch";
};

void run_pareto(const ParetoOptions& po) {
  const CommonOptions& o = po.common;
  const Study study = load_study_with_overrides(o);
  std::optional<tbb::global_control> threads;
  if (o.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, o.threads);
  TuneStudyOptions options;
  options.out_dir = output_directory(o, study);
  options.fingerprint_text = run_fingerprint(o, study);
  options.progress = default_progress_mode(o.quiet);
  options.threads = o.threads;
  options.backend = backend_options(po.backend);
  options.fingerprint_text += "\nbackend " + po.backend;
  const nlohmann::json doc = pareto_sweep(study, options);
  if (o.json) {
    std::cout << doc.dump(2) << '\n';
    return;
  }
  std::printf("pareto %s: %s (speed) against %s (chattering), means over the tuning set\n", study.name.c_str(),
              doc["speed"].get<std::string>().c_str(), doc["chattering"].get<std::string>().c_str());
  std::printf("%8s %14s %14s %s\n", "weight", "speed", "chattering", "front");
  std::printf("%8s %14.6g %14.6g %s\n", "paper", doc["baseline"]["speed"].get<double>(),
              doc["baseline"]["chattering"].get<double>(), "(reference)");
  for (const auto& p : doc["points"])
    std::printf("%8.3g %14.6g %14.6g %s\n", p["weight"].get<double>(), p["speed"].get<double>(),
                p["chattering"].get<double>(), p["non_dominated"].get<bool>() ? "yes" : "dominated");
  std::printf("wrote %s/pareto.json, pareto.csv, pareto.png/.svg and one tune result per weight\n",
              options.out_dir.string().c_str());
}

}  // namespace

void add_pareto_command(CLI::App& app) {
  auto options = std::make_shared<ParetoOptions>();
  CLI::App* cmd = app.add_subcommand("pareto", "speed-versus-chattering front: one tune per weight of [pareto]");
  add_common_options(*cmd, options->common);
  add_backend_option(*cmd, options->backend);
  cmd->callback([options] { run_pareto(*options); });
}

}  // namespace smctune::cli
