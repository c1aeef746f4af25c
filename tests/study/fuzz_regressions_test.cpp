// The inputs kept in fuzz/regressions/ for the classes of issue 21 (deep keys and
// headers, a name that escapes, a deep --set value, a huge cost token, subnormal
// numbers, deep JSON, a negative gain, a garbage CSV), each through the product code the
// fuzz targets call: every one is refused with the documented StudyError (or, for the
// subnormal line, accepted), none crashes. The fuzz targets run them first too.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "report/cost_input.hpp"
#include "analysis/run_csv.hpp"
#include "analysis/run_file_reading.hpp"
#include "analysis/run_gains_check.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"
#include "support/cli_runner.hpp"

using namespace smctune;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const fs::path kRegressions = fs::path(SMCTUNE_SOURCE_DIR) / "fuzz" / "regressions";

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace

TEST_CASE("fuzz regressions: deep study keys, a deep --set value and an escaping name are refused", "[fuzz][bounds]") {
  const std::string dir = test::temporary_directory("fuzz-regressions");
  for (const auto& [file, message] : std::vector<std::pair<std::string, std::string>>{
           {"deep-dotted-key", "rule a key path at most 64 deep"},
           {"deep-table-header", "rule a key path at most 64 deep"},
           {"header-plus-dotted-key", "rule a key path at most 64 deep"},
           {"name-escape", "key 'study.name': rule a study name"}}) {
    INFO(file);
    fs::copy_file(kRegressions / "study_parser" / file, dir + "/study.toml", fs::copy_options::overwrite_existing);
    CHECK_THROWS_WITH(load_study(dir + "/study.toml"), Contains(message));
  }
  Study study = load_study(fs::path(SMCTUNE_SOURCE_DIR) / "studies/tune-pendulum.toml");
  CHECK_THROWS_WITH(apply_override(study, slurp(kRegressions / "set_override" / "deep-inline-value")),
                    Contains("rule a key path at most 64 deep") && Contains("characters)"));
  // The fallback that quotes a bare word reaches the parser too: scanned as well.
  std::string smuggled = "k=abc\"\n";
  for (int i = 0; i < 5000; ++i) smuggled += "a.";
  CHECK_THROWS_WITH(apply_override(study, smuggled + "b = 1\n#"), Contains("rule a key path at most 64 deep"));
  fs::remove_all(dir);
}

TEST_CASE("fuzz regressions: cost stdin and run-folder files", "[fuzz][bounds]") {
  const std::string token = slurp(kRegressions / "cost_input" / "huge-token").substr(1);
  CHECK_THROWS_WITH(parse_unit_box_line(token, 1, 1), Contains("(12001 characters)' is not a number"));
  std::istringstream subnormal(slurp(kRegressions / "cost_input" / "subnormal").substr(1));
  std::string buffer;
  const auto first = read_cost_line(subnormal, 1, buffer);
  REQUIRE(first);
  CHECK(parse_unit_box_line(*first, 1, 2) == std::vector<double>{0.0, 4.9e-324});
  CHECK_THROWS_WITH(parse_unit_box_line(*read_cost_line(subnormal, 2, buffer), 2, 2), Contains("1e400 is outside the unit box"));

  CHECK_THROWS_WITH(parse_run_json(slurp(kRegressions / "run_files" / "deep-json").substr(1), "pareto.json"),
                    Contains("pareto.json: rule JSON nested at most 64 deep"));
  const auto gains = parse_run_json(slurp(kRegressions / "run_files" / "negative-gain").substr(1), "tuned.json");
  CHECK_THROWS_WITH(check_gains_json(gains["gains"], "gains", "tuned.json"),
                    Contains("tuned.json: key 'gains.k': rule k > 0, got -5"));
  CHECK_NOTHROW(check_gains_json(gains["baseline_gains"], "baseline_gains", "tuned.json"));
  // pareto.json: every gains object, wherever it is, named by its path.
  nlohmann::json pareto = {{"laws", {{{"paper", {{"gains", gains["baseline_gains"]}}}}}},
                           {"runs", {{{"front", {{{"gains", gains["baseline_gains"]}}, {{"gains", gains["gains"]}}}}}}}};
  CHECK_THROWS_WITH(check_every_gains_json(pareto, "pareto.json"),
                    Contains("pareto.json: key 'runs[0].front[1].gains.k': rule k > 0, got -5"));
  pareto["runs"][0]["front"][1]["gains"]["k"] = 2.0;
  CHECK_NOTHROW(check_every_gains_json(pareto, "pareto.json"));
  pareto["laws"][0]["paper"]["gains"]["gamma1"] = 2.5;
  CHECK_THROWS_WITH(check_every_gains_json(pareto, "pareto.json"),
                    Contains("key 'laws[0].paper.gains.gamma1': rule 1 < gamma1 < 2, got 2.5"));
  CHECK_THROWS_WITH(parse_run_csv(slurp(kRegressions / "run_files" / "garbage-comparison").substr(1), "comparison.csv",
                                  *run_csv_layout("comparison.csv")),
                    Contains("comparison.csv:5: corrupt: 1 columns, the header has 15"));
}
