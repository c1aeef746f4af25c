// smctune export TUNED.json|DIR|STUDY [--law L] [--out DIR] [--precision double|float] [--set name=value]...
// Writes the study's discrete controller, with the tuned gains of TUNED.json (or of the
// run folder DIR, or the study's own gains), as C99: <out>/smctune_controller.h and
// smctune_controller.c (codegen/c_controller.hpp, docs/export.md). Both files are
// written as one set (report/atomic_file.hpp). out: --out, else <run folder>/export
// (results/<study>/export for a study file). The same inputs give the same bytes.
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "cli/tuned_controller.hpp"
#include "codegen/c_controller.hpp"
#include "report/atomic_file.hpp"
#include "sim/plant_registry.hpp"
#include "util/study_error.hpp"

namespace smctune::cli {
namespace {

struct ExportOptions {
  CommonOptions common;
  std::string law;
  std::string precision = "double";
};

void run_export(const ExportOptions& o) {
  const SelectedController selected = select_controller(o.common, o.law);
  const Study& study = selected.study;
  CControllerRequest request;
  request.controller = selected.controller;
  request.model = study.plant;
  request.Ts = study.simulation.Ts;
  request.precision = o.precision == "float" ? CPrecision::single_precision : CPrecision::double_precision;
  const Provenance p = gather_provenance(0, false, study);
  request.provenance = {"Study: " + study.name + " (" + study.origin() + ")",
                        "Gains: " + selected.gains_from,
                        "smctune " + p.smctune + ", commit " + p.git_commit + (p.git_dirty ? " (modified)" : "")};
  CControllerSource code;
  try {
    code = c_controller_source(request);
  } catch (const std::invalid_argument& e) {
    throw StudyError(study.origin() + ": " + e.what());
  }
  const std::string out = o.common.out_dir.empty() ? (selected.folder / "export").string() : o.common.out_dir;
  ResultFolder folder(out);
  write_file_atomic(folder.staging() / "smctune_controller.h", code.header);
  write_file_atomic(folder.staging() / "smctune_controller.c", code.source);
  folder.commit({"smctune_controller.c"});
  if (o.common.quiet) return;
  std::printf("%s controller of %s (%s, %s), Ts = %g s, measures %s\n", std::string(to_string(request.controller.law)).c_str(),
              study.name.c_str(), registered_plant(study.plant.type).name.c_str(), selected.gains_from.c_str(), request.Ts,
              code.measured == 2 ? "the positions x1, x3 (velocities estimated)" : "the state x1..x4");
  std::printf("one step, every branch: %d pow, %d sqrt, %d sin/cos, %d add/subtract/multiply/divide\n", code.pow_calls,
              code.sqrt_calls, code.trig_calls, code.arithmetic);
  std::printf("wrote %s/smctune_controller.h, smctune_controller.c (%s)\n", out.c_str(), o.precision.c_str());
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "write the tuned discrete controller as C99 (smctune_controller.h, .c)");
  cmd->add_option("input", options->common.study_path, "tuned.json, a tune run folder, or a study file")->required();
  cmd->add_option("--set", options->common.overrides, "override a study value: name=value (repeatable)");
  cmd->add_option("--out", options->common.out_dir, "output folder (default: <run folder>/export)")->check(non_empty_out_dir());
  cmd->add_option("--law", options->law, "the law (default: tuned.json's, or the study's first)")->check(CLI::IsMember(law_kind_names()));
  cmd->add_option("--precision", options->precision, "arithmetic of the generated code: double or float")
      ->check(CLI::IsMember({"double", "float"}));
  cmd->add_flag("--quiet", options->common.quiet, "print nothing");
  cmd->callback([options] { run_export(*options); });
}

}  // namespace smctune::cli
