// smctune report DIR
// Rebuilds the report of a tune, pareto, fit or evaluate run folder (report/run_report.hpp):
// DIR/report.md, DIR/report.html (figures embedded) and DIR/report/ (figure data, gnuplot
// scripts, PNG, SVG). A missing or corrupt input file: exit 2, the file named, nothing
// written; the three are written as one set (report/atomic_file.hpp ResultFolder). The
// verbs themselves call finish_run_folder() at the end of a run, on their staging folder.
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "analysis/run_review.hpp"
#include "report/atomic_file.hpp"
#include "report/run_record.hpp"
#include "report/run_report.hpp"

#include "sim/batch_simulation.hpp"

namespace smctune::cli {

void add_report_option(CLI::App& command, CommonOptions& options) {
  command.add_flag("--no-report", options.no_report, "do not write report.md, report.html and report/ at the end");
}

void write_folder_report(const std::filesystem::path& dir) { write_run_report(review_run_folder(dir), dir); }

void finish_run_folder(const std::string& verb, const CommonOptions& common, const Study& study,
                       const std::string& out_dir, const nlohmann::json& options, double wall_time_s,
                       const nlohmann::json& simulator) {
  RunRecord record;
  record.verb = verb;
  record.overrides = common.overrides;
  record.options = options;
  record.provenance = run_record_provenance(common, study, simulator, wall_time_s);
  write_run_record(out_dir, study, record);
  if (!common.no_report) write_folder_report(out_dir);
}

void add_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("report", "write report.md and report.html of a tune, pareto, fit or evaluate folder");
  cmd->add_option("dir", *dir, "the run's output folder (results/<study>)")->required();
  cmd->callback([dir] {
    // Read and check everything first (a refusal writes nothing), then the report's
    // files as one set: report/, report.html, report.md replace the old ones together.
    const PreparedRunReport report = prepare_run_report(review_run_folder(*dir), *dir);
    ResultFolder folder(*dir);
    write_prepared_report(report, folder.staging(), *dir);
    folder.commit({"report.md"});
    std::printf("wrote %s/report.md, report.html and report/\n", dir->c_str());
  });
}

}  // namespace smctune::cli
