// libFuzzer target: the readers `smctune report` applies to a run folder's files
// (src/analysis/run_file_reading.hpp, run_csv.hpp, run_gains_check.hpp): the JSON reader with
// its depth limit and the gains rule of tuned.json, and the CSV reader with the layout
// of each CSV a verb writes.
//
// The input's first byte chooses the file (byte % 9): 0..6 the CSVs (history.csv,
// comparison.csv, metrics.csv, scenarios.csv, pareto.csv, pareto_paper.csv,
// hypervolume.csv), 7 tuned.json (parsed, then its "gains" and "baseline_gains" checked
// when present), 8 pareto.json (parsed, then every "gains" object in it checked); the
// rest is the file's text. Expected: the
// parsed content or a StudyError naming the file (fuzz_support.hpp: anything else is a
// finding). Properties on what is accepted:
//   - CSV: the header is the layout's (whole, or its leading names), every row has the
//     header's column count, every cell outside the word columns is empty or a number
//     strtod reads whole;
//   - JSON: no value nested deeper than max_run_json_depth;
//   - gains: every value finite and inside its parameter's rule.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "analysis/run_csv.hpp"
#include "analysis/run_file_reading.hpp"
#include "analysis/run_gains_check.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"

namespace {

[[noreturn]] void property_broken(const char* what) {
  std::fprintf(stderr, "run_files fuzzer: property broken: %s\n", what);
  std::abort();
}

std::size_t depth_of(const nlohmann::json& j) {
  // Iterative (the document is at most max_run_json_depth deep if the property holds,
  // but the check must not trust that).
  std::size_t deepest = 0;
  std::vector<std::pair<const nlohmann::json*, std::size_t>> stack{{&j, 0}};
  while (!stack.empty()) {
    const auto [node, depth] = stack.back();
    stack.pop_back();
    if (!node->is_structured()) continue;
    deepest = std::max(deepest, depth + 1);
    for (const auto& child : *node) stack.emplace_back(&child, depth + 1);
  }
  return deepest;
}

void check_csv(const std::vector<std::vector<std::string>>& rows, const smctune::RunCsvLayout& layout) {
  const auto& header = rows.front();
  if (header.size() < layout.header.size()) property_broken("an accepted header is shorter than the layout's");
  if (layout.exact && header != layout.header) property_broken("an accepted header is not the layout's");
  for (std::size_t i = 0; i < layout.header.size(); ++i)
    if (header[i] != layout.header[i]) property_broken("an accepted header does not start with the layout's");
  for (const auto& row : rows) {
    if (row.size() != header.size()) property_broken("an accepted row has another column count");
    for (std::size_t c = 0; c < row.size() && &row != &rows.front(); ++c) {
      if (row[c].empty() || std::find(layout.words.begin(), layout.words.end(), header[c]) != layout.words.end()) continue;
      char* end = nullptr;
      std::strtod(row[c].c_str(), &end);
      if (end != row[c].c_str() + row[c].size()) property_broken("an accepted numeric cell is not a number");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kCsv[] = {"history.csv",  "comparison.csv",   "metrics.csv",    "scenarios.csv",
                                     "pareto.csv",   "pareto_paper.csv", "hypervolume.csv"};
  const unsigned which = data[0] % 9;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (which < 7) {
      const auto layout = smctune::run_csv_layout(kCsv[which]);
      if (!layout) property_broken("no layout for a file the verbs write");
      check_csv(smctune::parse_run_csv(text, kCsv[which], *layout), *layout);
      return 0;
    }
    const nlohmann::json doc = smctune::parse_run_json(text, which == 7 ? "tuned.json" : "pareto.json");
    if (depth_of(doc) > smctune::max_run_json_depth + 1) property_broken("an accepted JSON is nested too deep");
    if (which == 8) smctune::check_every_gains_json(doc, "pareto.json");
    if (which == 7 && doc.is_object()) {
      for (const char* key : {"gains", "baseline_gains"}) {
        if (!doc.contains(key)) continue;
        smctune::check_gains_json(doc[key], key, "tuned.json");
        for (const auto& [name, value] : doc[key].items()) {
          const double v = value.get<double>();
          if (!std::isfinite(v) || smctune::real_parameter_rule_violation(name, v))
            property_broken("an accepted gain breaks its rule");
        }
      }
    }
  } catch (const smctune::StudyError&) {
    return 0;  // the documented refusal of a corrupt file
  }
  return 0;
}
