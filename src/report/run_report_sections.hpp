#pragma once
// The verb-specific sections of a run report (report/run_report.hpp), one file each:
// tune_run_report.cpp, evaluate_run_report.cpp, fit_run_report.cpp, pareto_run_report.cpp.
// Each formats what analysis/run_review.hpp computed and the files it reads from DIR
// (StudyError naming a missing or corrupt one); nothing is simulated, resolved or written
// here.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/run_review.hpp"
#include "report/report_text.hpp"
#include "scenario/scenario_set.hpp"

namespace smctune {

ReportSection tune_report_section(const LoadedRun& run, const TuneRunReview& review, const std::filesystem::path& dir);
ReportSection evaluate_report_section(const LoadedRun& run, const EvaluateRunReview& review,
                                      const std::filesystem::path& dir);
ReportSection fit_report_section(const LoadedRun& run, const std::filesystem::path& dir);
ReportSection pareto_report_section(const LoadedRun& run, const std::filesystem::path& dir);

/// The resolved scenarios as a table (id, x1 in deg, x2, x3, x4, g, L, m1, m2, Ts,
/// disturbance and its scale).
std::string scenario_table(const ScenarioSet& set);
/// "Plant `cart_pendulum`: x1 = pendulum (rad), x3 = cart (m), u = force (N)." and a blank
/// line: the plant type's names of its coordinates and input.
std::string plant_line(const PlantParams& plant);

}  // namespace smctune
