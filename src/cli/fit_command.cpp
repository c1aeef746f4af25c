// smctune fit STUDY [--set name=value]... [--json] [--out DIR] [--no-report]
// Issue 5: exact reaching-time curves, Ceres fits of T(s0) models, analytic bounds, the
// gain-space surrogate of the PDPRL supremum, and the closed-loop reaching times next to
// their 1-D predictions. Writes <out>/fit.json (atomically), reaching_time_<law>.csv,
// reaching_time_<law>_simulated.csv, reaching_time.gp and, with gnuplot, reaching_time.png
// and .svg. --json prints fit.json's document on stdout and nothing else.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "report/atomic_file.hpp"
#include "report/gnuplot.hpp"
#include "report/reaching_fit_report.hpp"
#include "study/study_problems.hpp"

namespace smctune::cli {
namespace {

void run_fit(const CommonOptions& o) {
  const auto started = std::chrono::steady_clock::now();
  const Study study = load_study_with_overrides(o);
  const ReachingFitReport report = run_reaching_fit(reaching_fit_inputs(study));
  const nlohmann::json document = to_json(report);
  const std::string out = output_directory(o, study);
  // One result set: staged beside `out`, then put in place whole (report/atomic_file.hpp).
  ResultFolder folder(out);
  const std::string staging = folder.staging().string();
  for (const LawFit& f : report.laws) {
    write_file_atomic(staging + "/" + reaching_time_csv_name(f, false), reaching_time_csv(f));
    write_file_atomic(staging + "/" + reaching_time_csv_name(f, true), simulated_reaching_time_csv(f));
  }
  const bool plotted = render_gnuplot(staging + "/reaching_time.gp", reaching_time_plot_script(report, "reaching_time"));
  write_file_atomic(staging + "/fit.json", document.dump(2) + "\n");
  finish_run_folder("fit", o, study, staging, nlohmann::json::object(),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  folder.commit({"fit.json"});
  if (o.json) {
    std::cout << document.dump(2) << '\n';
    return;
  }
  std::printf("fit %s: T(s0) on [%g, %g], %zu points\n", report.study.c_str(), report.settings.s0_min,
              report.settings.s0_max, report.settings.points);
  for (const LawFit& f : report.laws) {
    std::printf("\n%-6s T_inf %s, model %s: max rel. residual %s (%s)\n", std::string(to_string(f.law)).c_str(),
                f.curve.supremum ? std::to_string(*f.curve.supremum).c_str() : "none (not fixed-time)",
                std::string(to_string(f.model.form)).c_str(),
                f.model.max_relative_residual ? std::to_string(*f.model.max_relative_residual).c_str() : "n/a",
                f.model.usable ? "usable" : "unusable");
    for (const auto& p : f.model.parameters)
      std::printf("  %-6s = %.6g  +- %s\n", p.name.c_str(), p.value,
                  p.standard_error ? std::to_string(*p.standard_error).c_str() : "n/a");
    if (f.bound) std::printf("  analytic bound %.6g s", *f.bound);
    if (f.printed_bound) std::printf(", (22) as printed %.6g s", *f.printed_bound);
    if (f.bound) std::printf("\n");
  }
  const auto& s = report.surrogate;
  std::printf("\nsurrogate of T_inf (seed %llu): corrected (22) / T_inf on %zu held-out sets: min %.3f, mean %.3f, "
              "max %.3f, violations %zu\n",
              static_cast<unsigned long long>(s.seed), s.tightness.samples, s.tightness.min_ratio,
              s.tightness.mean_ratio, s.tightness.max_ratio, s.tightness.violations);
  for (const auto& m : s.models)
    std::printf("  %-11s c = [%.4f, %.4f, %.4f]  R2 held out %.4f  max abs %.4g s  max rel %.4g\n",
                std::string(to_string(m.structure)).c_str(), m.c[0], m.c[1], m.c[2], m.r2_holdout,
                m.max_abs_error_holdout, m.max_rel_error_holdout);
  if (report.closed_loop && report.closed_loop->largest_gap) {
    const auto& run = report.closed_loop->runs[*report.closed_loop->largest_gap];
    std::printf("\nclosed loop (%zu runs, set %s): largest gap %+.4g s (%s, scenario %zu: measured %.4g s, 1-D %.4g s)\n",
                report.closed_loop->runs.size(), report.closed_loop->scenario_set.c_str(), *run.gap,
                std::string(to_string(run.law)).c_str(), run.scenario, *run.measured, run.predicted);
  }
  std::printf("\nwrote %s/fit.json%s\n", out.c_str(), plotted ? " and reaching_time.png/.svg" : " (gnuplot unavailable: no figure)");
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* cmd = app.add_subcommand("fit", "reaching-time models, bounds and the T_inf surrogate (Ceres)");
  add_common_options(*cmd, *options);
  add_report_option(*cmd, *options);
  cmd->callback([options] { run_fit(*options); });
}

}  // namespace smctune::cli
