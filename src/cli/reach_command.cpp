// smctune reach [STUDY] [--law L]... [--s0 X]... [--set name=value]... [--json]
// Reaching time of the 1-D dynamics s' = -R(s) (Section 2.1.2, Fig. 4) for each law and
// s0: exact (quadrature), simulated (rk4) and the supremum over s0 (null when the law is
// not fixed-time). Laws: --law, else the study's; s0: --s0, else the study's [reach] s0.
// Without a study the paper's gains (docs/parameters.md) are used, --set still applies.
// --json prints one document: an object {"law","s0","exact","simulated","sup"} when
// there is exactly one case, else an array of such objects.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "sim/reach_settings.hpp"
#include "sim/reaching_time.hpp"
#include "util/study_error.hpp"

namespace smctune::cli {
namespace {

struct ReachOptions {
  CommonOptions common;
  std::vector<std::string> laws;
  std::vector<double> s0;
};

nlohmann::json to_json(const ReachingTimeReport& r) {
  nlohmann::json j = {{"law", std::string(to_string(r.law))}, {"s0", r.s0}, {"exact", r.exact}, {"simulated", r.simulated}};
  j["sup"] = r.sup ? nlohmann::json(*r.sup) : nlohmann::json(nullptr);
  return j;
}

void run_reach(const ReachOptions& o) {
  // Laws first, so that `--law fprl --set k=3` is judged for FPRL only (the continuity
  // constraint binds the PDPRL alone); then the overrides, validated like the file.
  Study study;
  if (!o.common.study_path.empty()) study = load_study(o.common.study_path);
  else study.name = "reach";
  if (!o.laws.empty()) {
    study.laws.clear();
    for (const auto& l : o.laws) study.laws.push_back(*parse_law_kind(l));
  }
  apply_overrides(study, o.common.overrides);  // all of them, then one validation
  validate_study(study);
  const ReachSettings& reach = study.reach;
  std::vector<double> cases = o.s0.empty() ? reach.s0 : o.s0;
  if (o.s0.empty() && o.common.study_path.empty())
    throw StudyError("--s0: rule expected a value when no study is given, got nothing");
  for (double s0 : cases)
    if (!std::isfinite(s0)) throw StudyError("--s0: rule finite s0, got " + std::to_string(s0));

  std::vector<ReachingTimeReport> reports;
  for (LawKind law : study.laws)
    for (double s0 : cases) reports.push_back(reaching_time_report(law, study.controller.gains, s0, reach.simulation));

  if (o.common.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : reports) out.push_back(to_json(r));
    std::cout << (reports.size() == 1 ? out[0] : out).dump(2) << '\n';
    return;
  }
  std::printf("reaching time of s' = -R(s) (%s)\n", o.common.study_path.empty() ? "paper gains" : study.name.c_str());
  std::printf("%-6s %12s %14s %14s %12s %14s\n", "law", "s0", "exact [s]", "simulated [s]", "rel. diff", "sup [s]");
  for (const auto& r : reports) {
    const double rel = r.exact > 0.0 ? (r.simulated - r.exact) / r.exact : 0.0;
    std::printf("%-6s %12.6g %14.9f %14.9f %12.2e %14s\n", std::string(to_string(r.law)).c_str(), r.s0, r.exact,
                r.simulated, rel, r.sup ? std::to_string(*r.sup).c_str() : "none");
  }
}

}  // namespace

void add_reach_command(CLI::App& app) {
  auto options = std::make_shared<ReachOptions>();
  CLI::App* cmd = app.add_subcommand("reach", "reaching time of s' = -R(s): quadrature, rk4 simulation, supremum");
  add_common_options(*cmd, options->common, /*study_required=*/false);
  cmd->add_option("--law", options->laws, "laws (default: the study's)")->check(CLI::IsMember(law_kind_names()));
  cmd->add_option("--s0", options->s0, "initial sliding variable(s) (default: the study's [reach] s0)");
  cmd->callback([options] { run_reach(*options); });
}

}  // namespace smctune::cli
