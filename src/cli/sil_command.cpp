// smctune sil TUNED.json|DIR|STUDY --controller LIB.so [--law L] [--scenarios NAME]
//             [--set name=value]... [--json] [--out DIR]
// Software in the loop (docs/export.md): loads a controller compiled from the C code of
// `smctune export` as a shared object (dlopen; the symbols smctune_controller_reset,
// smctune_controller_step, smctune_controller_state_bytes), runs it in the library's
// closed loop in place of the library's discrete controller over a scenario set (default
// [scenarios].default), and compares the two sample by sample (codegen/
// software_in_the_loop.hpp). The library's SMCTUNE_MEASURED and SMCTUNE_TS must be the
// study's (its velocity estimator: exact 4, else 2; [simulation] Ts). Writes <out>/sil.json
// (default <run folder>/sil); prints a table, or with --json the document. Exit 0 either
// way; sil.json's "identical" says whether every scenario matched bit for bit.
#include <dlfcn.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/tuned_controller.hpp"
#include "codegen/c_controller.hpp"
#include "codegen/software_in_the_loop.hpp"
#include "report/atomic_file.hpp"
#include "util/study_error.hpp"

namespace smctune::cli {
namespace {

struct SilOptions {
  CommonOptions common;
  std::string law;
  std::string library;
  std::string scenario_set;
};

// The shared object, closed when the run ends.
class SharedObject {
 public:
  // A path without a slash is the file in the working directory, not a library searched
  // for on the library path (dlopen's rule).
  explicit SharedObject(const std::string& path)
      : handle_(dlopen((path.find('/') == std::string::npos ? "./" + path : path).c_str(), RTLD_NOW | RTLD_LOCAL)) {
    if (!handle_) throw StudyError("--controller: rule a shared object (.so) built from smctune_controller.c, got " + path + ": " + dlerror());
  }
  ~SharedObject() { dlclose(handle_); }
  SharedObject(const SharedObject&) = delete;
  SharedObject& operator=(const SharedObject&) = delete;
  template <class F>
  F symbol(const std::string& path, const char* name) const {
    void* s = dlsym(handle_, name);
    if (!s) throw StudyError("--controller: rule a library defining " + std::string(name) + ", got " + path);
    return reinterpret_cast<F>(s);
  }

 private:
  void* handle_;
};

void run_sil(const SilOptions& o) {
  const SelectedController selected = select_controller(o.common, o.law);
  const Study& study = selected.study;
  const SharedObject object(o.library);
  CControllerApi api;
  api.reset = object.symbol<void (*)(void*, const double*)>(o.library, "smctune_controller_reset");
  api.step = object.symbol<double (*)(void*, const double*)>(o.library, "smctune_controller_step");
  api.state_bytes = object.symbol<unsigned (*)()>(o.library, "smctune_controller_state_bytes");
  api.measured = object.symbol<int (*)()>(o.library, "smctune_controller_measured")();
  const double controller_Ts = object.symbol<double (*)()>(o.library, "smctune_controller_ts")();
  // The library built from another study's export would be compared with the wrong
  // controller: what it measures and its sample period must be the study's.
  const int study_measured = measured_channels(selected.controller);
  if (api.measured != study_measured)
    throw StudyError("--controller: rule SMCTUNE_MEASURED of the study's controller (" + std::to_string(study_measured) +
                     "), got " + std::to_string(api.measured) + " in " + o.library);
  if (controller_Ts != study.simulation.Ts)
    throw StudyError("--controller: rule SMCTUNE_TS of the study (" + std::to_string(study.simulation.Ts) + " s), got " +
                     std::to_string(controller_Ts) + " s in " + o.library);
  if (api.state_bytes() == 0) throw StudyError("--controller: rule a state of at least one byte, got 0 in " + o.library);

  ClosedLoopSpec base = study.closed_loop(selected.controller.law);
  base.controller = selected.controller;
  base.model = study.plant;
  base.options.metrics = study.objective.metrics;
  const ScenarioSet set = resolve_scenario_set(study, o.scenario_set);
  const SoftwareInTheLoop sil = run_software_in_the_loop(base, set, study.simulation.Ts, api);

  nlohmann::json rows = nlohmann::json::array();
  for (const LoopComparison& c : sil.scenarios)
    rows.push_back({{"scenario", c.scenario}, {"identical", c.identical}, {"samples", c.samples},
                    {"status_library", c.library_status}, {"status_external", c.external_status},
                    {"max_abs_du", c.max_abs_du}, {"settling_time_x1_library", c.settling_library},
                    {"settling_time_x1_external", c.settling_external},
                    {"chattering_energy_library", c.chattering_library},
                    {"chattering_energy_external", c.chattering_external}});
  const nlohmann::json document = {{"study", study.name},
                                   {"controller", o.library},
                                   {"gains_from", selected.gains_from},
                                   {"law", to_string(selected.controller.law)},
                                   {"scenario_set", set.name},
                                   {"scenarios_compared", sil.scenarios.size()},
                                   {"scenarios_skipped_other_Ts", sil.skipped_other_Ts},
                                   {"identical", sil.all_identical()},
                                   {"samples_compared", sil.samples()},
                                   {"scenarios_without_samples", sil.scenarios_without_samples()},
                                   {"max_abs_du", sil.max_abs_du()},
                                   {"max_abs_settling_difference_s", sil.max_abs_settling_difference()},
                                   {"max_relative_chattering_difference", sil.max_relative_chattering_difference()},
                                   {"per_scenario", rows}};
  const std::string out = o.common.out_dir.empty() ? (selected.folder / "sil").string() : o.common.out_dir;
  ResultFolder folder(out);
  write_file_atomic(folder.staging() / "sil.json", document.dump(2) + "\n");
  folder.commit();
  if (o.common.json) {
    std::cout << document.dump(2) << '\n';
    return;
  }
  std::printf("%s in the loop of %s, scenario set '%s': %zu scenarios compared (%zu skipped: another Ts)\n",
              o.library.c_str(), study.name.c_str(), set.name.c_str(), sil.scenarios.size(), sil.skipped_other_Ts);
  std::printf("identical to the library's discrete controller, bit for bit: %s (%ld samples", sil.all_identical() ? "yes" : "no",
              sil.samples());
  if (sil.scenarios_without_samples() > 0)
    std::printf("; %zu scenarios stopped before their first sample, nothing compared there", sil.scenarios_without_samples());
  std::printf(")\n");
  std::printf("max |du| = %.3g (units of u), max |d settling x1| = %.3g s, max relative d chattering energy = %.3g\n",
              sil.max_abs_du(), sil.max_abs_settling_difference(), sil.max_relative_chattering_difference());
  std::printf("wrote %s/sil.json\n", out.c_str());
}

}  // namespace

void add_sil_command(CLI::App& app) {
  auto options = std::make_shared<SilOptions>();
  CLI::App* cmd = app.add_subcommand("sil", "run an exported C controller (a .so) in the loop and compare it with the library");
  cmd->add_option("input", options->common.study_path, "tuned.json, a tune run folder, or a study file")->required();
  cmd->add_option("--controller", options->library, "the shared object built from smctune_controller.c")->required();
  cmd->add_option("--set", options->common.overrides, "override a study value: name=value (repeatable)");
  cmd->add_option("--law", options->law, "the law (default: tuned.json's, or the study's first)")->check(CLI::IsMember(law_kind_names()));
  cmd->add_option("--scenarios", options->scenario_set, "scenario set of [scenarios.sets] (default: [scenarios].default)");
  cmd->add_option("--out", options->common.out_dir, "output folder (default: <run folder>/sil)")->check(non_empty_out_dir());
  cmd->add_flag("--json", options->common.json, "print sil.json's document only");
  cmd->callback([options] { run_sil(*options); });
}

}  // namespace smctune::cli
