#pragma once
// The verb-specific sections of a run report (report/run_report.hpp), one file each:
// tune_run_report.cpp, evaluate_run_report.cpp, fit_run_report.cpp, pareto_run_report.cpp.
// Each reads the files it needs from DIR first (StudyError naming a missing or corrupt
// one), then computes; nothing is written here.
#include <filesystem>
#include <string>

#include "report/report_text.hpp"
#include "report/run_record.hpp"
#include "scenario/scenario_set.hpp"

namespace smctune {

ReportSection tune_report_section(const LoadedRun& run, const std::filesystem::path& dir);
ReportSection evaluate_report_section(const LoadedRun& run, const std::filesystem::path& dir);
ReportSection fit_report_section(const LoadedRun& run, const std::filesystem::path& dir);
ReportSection pareto_report_section(const LoadedRun& run, const std::filesystem::path& dir);

/// The resolved scenarios as a table (id, x1 in deg, x2, x3, x4, g, L, m1, m2, Ts,
/// disturbance and its scale).
std::string scenario_table(const ScenarioSet& set);

/// json[key] when present, else StudyError "<file>: no '<key>'".
const nlohmann::json& required_field(const nlohmann::json& json, const std::string& key, const std::filesystem::path& file);

/// A CSV file of the folder as rows of cells; StudyError "<file>: ..." when missing, empty,
/// or when a row's column count differs from the header's.
std::vector<std::vector<std::string>> read_run_csv(const std::filesystem::path& file);

}  // namespace smctune
