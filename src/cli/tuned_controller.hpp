#pragma once
// The controller a verb acts on (`export`, `sil`): from a tuning run's tuned.json (its
// folder's study copy and overrides, run.json, and the tuned gains), or from a study
// file (its own gains). docs/export.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace smctune::cli {

/// The tuned gains of tuned.json applied to `study` as --set overrides would be: the same
/// rules (a gain of -5 or a broken continuity constraint is refused, file named); `then`:
/// further name=value overrides applied after them (the command line's, which win).
ControllerSpec tuned_gains(const Study& study, const std::filesystem::path& tuned_json,
                           const std::vector<std::string>& then = {});

struct SelectedController {
  Study study;                  // the study (the run folder's copy, or the file), overrides applied
  ControllerSpec controller;    // law set, gains tuned or the study's
  std::string gains_from;       // "<path>/tuned.json" or "the study <file>"
  std::filesystem::path folder; // the run folder, or results/<study> for a study file
};

/// options.study_path: a tuned.json, a run folder holding one, or a study file; its
/// --set overrides apply to the study and then again over the tuned gains (a gain set
/// on the command line wins over tuned.json's). law: the
/// --law choice (empty: tuned.json's law, or the study's first). Throws StudyError for a
/// law tuned.json was not tuned for, or a law the study does not list.
SelectedController select_controller(const CommonOptions& options, const std::string& law);

}  // namespace smctune::cli
