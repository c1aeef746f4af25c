#pragma once
// The CSV files of a run folder (history.csv, comparison.csv, metrics.csv, scenarios.csv,
// pareto.csv, pareto_paper.csv, robustness.csv, hypervolume.csv) read back and checked
// against the layout their writers in report/ write, before a report uses a cell.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/plant_params.hpp"

namespace smctune {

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

}  // namespace smctune
