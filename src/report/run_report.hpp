#pragma once
// `smctune report DIR`: the report of a tune, pareto, fit or evaluate run folder, rebuilt
// from the folder alone (run.json, the copied study, the verb's JSON and CSV files;
// report/run_record.hpp), written as
//
//   DIR/report.md     Markdown: the study verbatim with its hash, how to regenerate the
//                     run, the resolved scenarios, the verb's sections (docs/reports.md),
//                     and last the provenance block, the only part that may differ
//                     between two runs of the same study and seed
//   DIR/report.html   the same Markdown rendered by cmark-gfm, figures embedded (base64)
//   DIR/report/       each figure's CSV data, gnuplot script, PNG and SVG
//
// Every number comes from the folder's JSON or from what analysis/run_review.hpp computed
// from it (resolved scenarios, simulations re-run from its gains); none is typed in, and
// nothing is computed here. A missing or corrupt input: StudyError naming the file
// (exit 2), thrown before anything is written.
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/run_review.hpp"
#include "report/report_text.hpp"

namespace smctune {

/// The line that starts the provenance block of every report.md.
inline constexpr const char* report_provenance_marker = "<!-- provenance: the only part of this report that may differ between two runs -->";

struct RunReport {
  std::string markdown;
  std::string html;
};

/// A report built from a run folder (everything read and checked), not yet written.
struct PreparedRunReport {
  std::string title;
  std::string markdown;
  std::vector<ReportFigure> figures;
};

/// Builds the report of the folder DIR that `review` (review_run_folder(DIR)) describes,
/// reading and checking the files it shows; writes nothing. Throws StudyError.
PreparedRunReport prepare_run_report(const RunReview& review, const std::filesystem::path& dir);

/// Writes `report` into OUT (OUT/report/ figure data, scripts and figures, then
/// OUT/report.md and OUT/report.html, figures embedded from OUT, else from `run_dir`,
/// the folder the report describes). Returns them.
RunReport write_prepared_report(const PreparedRunReport& report, const std::filesystem::path& out,
                                const std::filesystem::path& run_dir);

/// prepare_run_report(review, dir), then write_prepared_report(..., dir): what the verbs
/// call on the staging folder of their result set (report/atomic_file.hpp ResultFolder).
RunReport write_run_report(const RunReview& review, const std::filesystem::path& dir);

}  // namespace smctune
