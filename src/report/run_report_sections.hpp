#pragma once
// The verb-specific sections of a run report (report/run_report.hpp), one file each:
// tune_run_report.cpp, evaluate_run_report.cpp, fit_run_report.cpp, pareto_run_report.cpp.
// Each reads the files it needs from DIR first (StudyError naming a missing or corrupt
// one), then computes; nothing is written here.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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
/// "Plant `cart_pendulum`: x1 = pendulum (rad), x3 = cart (m), u = force (N)." and a blank
/// line: the plant type's names of its coordinates and input.
std::string plant_line(const PlantParams& plant);

/// json[key] when present, else StudyError "<file>: no '<key>'".
const nlohmann::json& required_field(const nlohmann::json& json, const std::string& key, const std::filesystem::path& file);

/// A CSV file of the folder as rows of cells; StudyError "<file>: ..." when missing, empty,
/// or when a row's column count differs from the header's.
std::vector<std::vector<std::string>> read_run_csv(const std::filesystem::path& file);

/// How the verbs write one CSV of a run folder: the header's leading names (the whole
/// header when `exact`; tune's history.csv, evaluate's metrics.csv and pareto.csv go on
/// with one column per searched value, objective or requirement), and the columns whose
/// cells are words (law, status, ...). Every other cell is empty or a number strtod reads
/// whole (inf and nan included: the writers print what they computed).
struct RunCsvLayout {
  std::vector<std::string> header;
  bool exact = true;
  std::vector<std::string> words;
};

/// The layout of `name` (history.csv, comparison.csv, metrics.csv, scenarios.csv,
/// pareto.csv, pareto_paper.csv, hypervolume.csv); nothing for another name.
/// scenarios.csv's is the cart-pendulum's: scenarios_csv_layout gives any plant's.
std::optional<RunCsvLayout> run_csv_layout(std::string_view name);
/// scenarios.csv of a study of this plant type: id, x1_deg, x1..x4, the type's parameters
/// by name, Ts, disturbance, disturbance_scale, rig.
RunCsvLayout scenarios_csv_layout(const PlantParams& plant);

/// `text` (the file `file`) parsed as read_run_csv does and checked against `layout`:
/// StudyError "<file>:<line>: ..." naming the rule, the column and the cell (at most 64
/// characters of it) of the first violation.
std::vector<std::vector<std::string>> parse_run_csv(std::string_view text, const std::filesystem::path& file,
                                                    const RunCsvLayout& layout);

/// read_run_csv with the layout of the file's name (run_csv_layout).
std::vector<std::vector<std::string>> read_checked_run_csv(const std::filesystem::path& file);

/// The gains object `key` of a run's JSON (tuned.json "gains", "baseline_gains"): every
/// value a finite number obeying its parameter's rule of docs/parameters.md (the rules of
/// a study file: real_parameter_rule_violation), every name a controller parameter.
/// StudyError "<file>: key '<key>.<name>': rule <rule>, got <value>".
void check_gains_json(const nlohmann::json& gains, const std::string& key, const std::filesystem::path& file);

/// check_gains_json on every object member named "gains" anywhere in `document`
/// (pareto.json: each front point's and each law's paper gains), the key named by its
/// path ("runs[0].front[3].gains"). Iterative: the depth of `document` is bounded by
/// read_run_json, not trusted here.
void check_every_gains_json(const nlohmann::json& document, const std::filesystem::path& file);

}  // namespace smctune
