// `smctune report` and the reports tune and evaluate write at the end
// (report/run_report.hpp, docs/reports.md):
//   - a small tune run twice with the same seed, at 1 and at 2 threads, gives a
//     byte-identical report.md outside its provenance block; --no-report writes none;
//   - the numbers of the report (gains, every objective of both gain sets, the
//     re-simulated responses, the evaluate distribution) read back equal the JSON they
//     came from (to the 6 significant digits the report prints);
//   - a folder with a missing or corrupt file is refused with exit code 2 and a message
//     naming the file, and nothing is written.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/run_report.hpp"
#include "support/cli_runner.hpp"
#include "support/small_tune_study.hpp"
#include "support/study_text.hpp"

using smctune::test::slurp;
namespace fs = std::filesystem;

namespace {

// report.md up to its provenance marker.
std::string outside_provenance(const std::string& report) {
  const auto at = report.find(smctune::report_provenance_marker);
  REQUIRE(at != std::string::npos);
  return report.substr(0, at);
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
      while (!cell.empty() && cell.back() == ' ') cell.pop_back();
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return cells;
}

// Every row of the first table after `heading` whose header is `first_column`, as cells.
std::vector<std::vector<std::string>> table_after(const std::string& md, const std::string& heading,
                                                  const std::string& first_column) {
  const auto h = md.find(heading);
  REQUIRE(h != std::string::npos);
  std::istringstream in(md.substr(h));
  std::string line;
  bool inside = false;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (!inside) {
      if (line.rfind("| " + first_column + " |", 0) == 0) {
        inside = true;
        std::getline(in, line);  // |---|
      }
      continue;
    }
    if (line.empty() || line[0] != '|') break;
    rows.push_back(cells_of(line));
  }
  REQUIRE(!rows.empty());
  return rows;
}

// A printed %.6g number equals the JSON double to its printed precision.
void check_printed(const std::string& printed, double value) {
  INFO("printed " << printed << " for " << value);
  const double read = std::stod(printed);
  CHECK(read == Approx(value).epsilon(1e-5).margin(1e-300));
}

std::map<std::string, std::uintmax_t> listing(const std::string& dir) {
  std::map<std::string, std::uintmax_t> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out[e.path().string()] = e.is_regular_file() ? e.file_size() : 0;
  return out;
}

}  // namespace

TEST_CASE("tune writes a report byte-identical outside provenance at 1 and 2 threads", "[cli][report]") {
  const std::string dir = smctune::test::temporary_directory("report-tune");
  smctune::test::write_text(dir + "/study.toml", smctune::test::small_tune_study(12, 4));
  const auto one = smctune::test::run_cli("tune '" + dir + "/study.toml' --quiet --threads 1 --out '" + dir + "/one'");
  REQUIRE(one.exit_code == 0);
  const auto two = smctune::test::run_cli("tune '" + dir + "/study.toml' --quiet --threads 2 --out '" + dir + "/two'");
  REQUIRE(two.exit_code == 0);
  const std::string a = slurp(dir + "/one/report.md"), b = slurp(dir + "/two/report.md");
  REQUIRE(!a.empty());
  CHECK(outside_provenance(a) == outside_provenance(b));
  CHECK(a != b);  // the provenance block records --threads and the command line
  CHECK(fs::exists(dir + "/one/report.html"));
  CHECK(slurp(dir + "/one/report.html").find("data:image/png;base64,") != std::string::npos);

  // `smctune report` on the folder rebuilds the same report.
  const auto again = smctune::test::run_cli("report '" + dir + "/one'");
  REQUIRE(again.exit_code == 0);
  CHECK(outside_provenance(slurp(dir + "/one/report.md")) == outside_provenance(a));

  const auto none = smctune::test::run_cli("tune '" + dir + "/study.toml' --quiet --no-report --out '" + dir + "/none'");
  REQUIRE(none.exit_code == 0);
  CHECK(fs::exists(dir + "/none/tuned.json"));
  CHECK(fs::exists(dir + "/none/run.json"));
  CHECK_FALSE(fs::exists(dir + "/none/report.md"));
  CHECK_FALSE(fs::exists(dir + "/none/report.html"));

  SECTION("the numbers of the report are tuned.json's") {
    const auto tuned = nlohmann::json::parse(slurp(dir + "/one/tuned.json"));
    const auto gains = table_after(a, "## Gains", "parameter");
    REQUIRE(gains.size() == tuned["gains"].size());
    for (const auto& row : gains) {
      check_printed(row[1], tuned["baseline_gains"][row[0]].get<double>());
      check_printed(row[2], tuned["gains"][row[0]].get<double>());
    }
    const auto coordinates = table_after(a, "## Gains", "coordinate");
    for (const auto& row : coordinates) check_printed(row[5], tuned["searched"][row[0]].get<double>());
    const auto objectives = table_after(a, "### Set `small` (tuning", "objective");
    const auto& compared = tuned["comparison"][0]["objectives"];
    REQUIRE(objectives.size() == compared.size());
    for (std::size_t i = 0; i < objectives.size(); ++i) {
      CHECK(objectives[i][0] == compared[i]["objective"].get<std::string>());
      check_printed(objectives[i][4], compared[i]["baseline"].get<double>());
      check_printed(objectives[i][5], compared[i]["tuned"].get<double>());
    }
    // The responses were re-simulated from the gains: the re-simulated objective equals tuned.json's.
    const auto responses = table_after(a, "## Responses", "scenario");
    const std::string key = "ranked by the tuned gains' `";
    const auto k = a.find(key);
    REQUIRE(k != std::string::npos);
    const std::string ranking = a.substr(k + key.size(), a.find('`', k + key.size()) - k - key.size());
    REQUIRE(responses.size() == 3);
    for (const auto& row : responses) {
      CHECK(row[4] == row[5]);
      const std::size_t id = std::stoul(row[1]);
      check_printed(row[4], tuned["tuning_set"]["per_scenario"][id]["objectives"][ranking].get<double>());
    }
  }

  SECTION("a missing or corrupt file is refused, naming it, and nothing is written") {
    const std::string folder = dir + "/one";
    fs::remove(folder + "/report.md");
    fs::remove(folder + "/report.html");
    fs::remove_all(folder + "/report");
    const auto expect_refused = [&](const std::string& file) {
      const auto before = listing(folder);
      const auto run = smctune::test::run_cli("report '" + folder + "'");
      CHECK(run.exit_code == 2);
      CHECK(run.err.find(file) != std::string::npos);
      CHECK(listing(folder) == before);
      CHECK_FALSE(fs::exists(folder + "/report.md"));
    };
    const std::string history = slurp(folder + "/history.csv");
    fs::remove(folder + "/history.csv");
    expect_refused("history.csv");
    smctune::test::write_text(folder + "/history.csv", history.substr(0, history.size() / 2) + "1,2\n");
    expect_refused("history.csv");
    smctune::test::write_text(folder + "/history.csv", history);

    const std::string tuned = slurp(folder + "/tuned.json");
    smctune::test::write_text(folder + "/tuned.json", tuned.substr(0, tuned.size() / 2));
    expect_refused("tuned.json");
    smctune::test::write_text(folder + "/tuned.json", tuned);

    const std::string study = slurp(folder + "/study/study.toml");
    REQUIRE(!study.empty());
    smctune::test::write_text(folder + "/study/study.toml", study + "# edited\n");
    expect_refused("study/study.toml");
    smctune::test::write_text(folder + "/study/study.toml", study);

    fs::remove(folder + "/run.json");
    expect_refused("run.json");
    CHECK(smctune::test::run_cli("report '" + dir + "/does-not-exist'").exit_code == 2);
  }
  fs::remove_all(dir);
}

TEST_CASE("evaluate writes a report whose distribution table is evaluate.json's", "[cli][report]") {
  const std::string dir = smctune::test::temporary_directory("report-evaluate");
  smctune::test::write_text(dir + "/study.toml", smctune::test::small_tune_study(4, 0));
  const auto run = smctune::test::run_cli("evaluate '" + dir + "/study.toml' --out '" + dir + "/e'");
  REQUIRE(run.exit_code == 0);
  const std::string md = slurp(dir + "/e/report.md");
  REQUIRE(!md.empty());
  CHECK(fs::exists(dir + "/e/report/distribution.png"));
  const auto doc = nlohmann::json::parse(slurp(dir + "/e/evaluate.json"));
  const auto rows = table_after(md, "## Distribution over the scenarios", "objective");
  std::size_t checked = 0;
  for (const auto& row : rows) {
    const auto& agg = doc["evaluations"][0]["aggregated"][row[0]];
    check_printed(row[5], agg["mean"].get<double>());
    check_printed(row[7], agg["max"].get<double>());
    // min <= median <= mean-or-not, but always min <= max
    CHECK(std::stod(row[3]) <= std::stod(row[7]) * (1 + 1e-9) + 1e-300);
    ++checked;
  }
  CHECK(checked == doc["evaluations"][0]["aggregated"].size());
  // run.json names the simulator the run used, as evaluate.json does.
  const auto record = nlohmann::json::parse(slurp(dir + "/e/run.json"));
  CHECK(record["provenance"]["backend"] == doc["provenance"]["backend"]);
  CHECK(record["provenance"]["batch_width"] == doc["provenance"]["batch_width"]);
  const auto scalar = smctune::test::run_cli("evaluate '" + dir + "/study.toml' --backend scalar --no-report --out '" + dir + "/s'");
  REQUIRE(scalar.exit_code == 0);
  const auto scalar_record = nlohmann::json::parse(slurp(dir + "/s/run.json"));
  CHECK(scalar_record["provenance"]["backend"] == "scalar");
  CHECK(scalar_record["provenance"]["batch_width"] == 0);
  fs::remove_all(dir);
}

TEST_CASE("pareto writes a report of whatever pareto.json holds", "[cli][report][pareto]") {
  const std::string dir = smctune::test::temporary_directory("report-pareto");
  smctune::test::write_text(dir + "/p.toml", R"([study]
name = "tiny-pareto-report"
seed = 2
[initial]
x1_deg = -30.0
[simulation]
horizon = 2.0
[controller]
laws = ["pdprl"]
[scenarios]
default = "two"
[scenarios.disturbances]
none = []
[[scenarios.sets.two]]
x1_deg = [-30.0, 20.0]
[tune]
[tune.free]
lambda1 = { lower = 1.0, upper = 10.0, log = true }
[[tune.stage]]
algorithm = "LN_BOBYQA"
max_evaluations = 8
[pareto]
laws = ["pdprl"]
methods = ["weighted", "nsga2"]
budget = 40
population = 8
weights = [0.0, 1.0]
reference = [3.0, 2000.0]
)");
  const auto run = smctune::test::run_cli("pareto '" + dir + "/p.toml' --out '" + dir + "/out' --quiet");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const std::string md = slurp(dir + "/out/report.md");
  REQUIRE(!md.empty());
  auto doc = nlohmann::json::parse(slurp(dir + "/out/pareto.json"));
  REQUIRE(doc.contains("runs"));
  const auto rows = table_after(md, "### `runs`", "point");
  REQUIRE(rows.size() == doc["runs"].size());
  // The summary table: one row per run, its hypervolume as pareto.json has it.
  const auto summary = table_after(md, "Hypervolume of each run", "law");
  REQUIRE(summary.size() == doc["runs"].size());
  for (std::size_t i = 0; i < summary.size(); ++i) {
    CHECK(summary[i][0] == doc["runs"][i]["law"].get<std::string>());
    CHECK(std::stod(summary[i][4]) == Approx(doc["runs"][i]["hypervolume"].get<double>()).epsilon(1e-5));
  }
  CHECK(md.find("**Verdict**") != std::string::npos);
  CHECK(md.find("Hypervolume: `") == std::string::npos);  // a section only for a hypervolume object
  // Fields added to pareto.json appear without a code change; hypervolume and knee get sections.
  doc["hypervolume"] = {{"value", 0.4375}, {"reference", {3.0, 700.0}}};
  doc["knee"] = {{"directory", "w_00"}, {"weight", 0.0}};
  smctune::test::write_text(dir + "/out/pareto.json", doc.dump(2) + "\n");
  REQUIRE(smctune::test::run_cli("report '" + dir + "/out'").exit_code == 0);
  const std::string again = slurp(dir + "/out/report.md");
  CHECK(again.find("Hypervolume: `hypervolume`") != std::string::npos);
  CHECK(again.find("| value | 0.4375 |") != std::string::npos);
  CHECK(again.find("Knee: `knee`") != std::string::npos);
  fs::remove_all(dir);
}
