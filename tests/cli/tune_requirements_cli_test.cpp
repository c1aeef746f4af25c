// `smctune tune` under [requirements], end to end on the tiny study of tune_cli_test
// (2 scenarios, 3 s, small budgets): a feasibility-first stage (CRS2) then a stage with
// NLopt inequality constraints (COBYLA) end "feasible", byte-identical at 1 and 2
// threads and after --resume from a cut log; a requirement no point can meet ends
// "infeasible" with exit code 3, the least-violating point and its margins.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/tiny_tune_study.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

const std::string kStages = R"([[tune.stage]]
algorithm = "GN_CRS2_LM"
max_evaluations = 30
[[tune.stage]]
algorithm = "LN_COBYLA"
max_evaluations = 20
)";

const std::string kRequirements = R"([requirements]
max_abs_u = { aggregate = "max", max = "baseline" }
chattering_tv = { aggregate = "mean", max = "baseline" }
settling_time_x3 = { aggregate = "mean", max = { baseline = 1.0 } }
)";

std::string with_requirements(const std::string& requirements) {
  std::string text = test::tiny_study(kStages);
  text.replace(text.find("[tune]\n"), 7, requirements + "[tune]\n");
  return text;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// tuned.json without its "provenance" (wall time, commit, threads, replayed count).
std::string without_provenance(const std::string& path) {
  nlohmann::json j = nlohmann::json::parse(slurp(path));
  REQUIRE(j.contains("provenance"));
  j.erase("provenance");
  return j.dump(1);
}

void expect_same_results(const std::string& a, const std::string& b) {
  CHECK(without_provenance(a + "/tuned.json") == without_provenance(b + "/tuned.json"));
  for (const char* f : {"history.csv", "comparison.csv", "evaluations.log"}) {
    INFO(f);
    const std::string x = slurp(a + "/" + f), y = slurp(b + "/" + f);
    CHECK(!x.empty());
    CHECK(x == y);
  }
}

}  // namespace

TEST_CASE("tune with requirements: feasible, deterministic at 1 and 2 threads, resumes bit for bit", "[tune][cli][requirements]") {
  const std::string dir = test::temporary_directory("tune-req");
  test::write_text(dir + "/s.toml", with_requirements(kRequirements));
  const auto one = test::run_cli("tune '" + dir + "/s.toml' --threads 1 --quiet --out '" + dir + "/one'");
  const auto two = test::run_cli("tune '" + dir + "/s.toml' --threads 2 --quiet --out '" + dir + "/two'");
  INFO(one.err << two.err);
  REQUIRE(one.exit_code == 0);
  REQUIRE(two.exit_code == 0);
  expect_same_results(dir + "/one", dir + "/two");
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/one/tuned.json"));
  CHECK(j["status"] == "feasible");
  CHECK(j["requirements"]["tuning_set"]["feasible"] == true);
  CHECK(j["requirements"]["tuning_set"]["limits"].size() == 3);
  CHECK(j["requirements"].contains("heldout_set"));
  for (const auto& l : j["requirements"]["tuning_set"]["limits"]) CHECK(l["margin"].get<double>() >= 0.0);
  CHECK(j["stages"][0]["constraint_handling"] == "feasibility-first ranking");
  CHECK(j["stages"][1]["constraint_handling"] == "nlopt inequality constraints");
  CHECK(j["residuals"]["continuity_k_k1_k2_minus_eps1_eps2"].get<double>() == 0.0);
  // Every objective of the catalogue, with its direction, on both sets.
  REQUIRE(j["comparison"].size() == 2);
  for (const auto& set : j["comparison"]) {
    CHECK(set["objectives"].size() >= 30);
    for (const auto& o : set["objectives"]) CHECK(o.contains("direction"));
    CHECK(set.contains("dominates_baseline"));
  }
  CHECK_THAT(one.out, Contains("requirements on the tuning set: feasible"));
  CHECK_THAT(one.out, Contains("chattering_energy"));

  // Resume from the log of a run killed after 27 records (halfway through the 28th).
  std::filesystem::create_directories(dir + "/cut");
  const std::string log = slurp(dir + "/one/evaluations.log");
  std::size_t pos = 0;
  for (int lines = 0; lines < 3 + 27; ++lines) pos = log.find('\n', pos) + 1;
  test::write_text(dir + "/cut/evaluations.log", log.substr(0, pos + 11));
  const auto resumed = test::run_cli("tune '" + dir + "/s.toml' --resume --quiet --out '" + dir + "/cut'");
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  expect_same_results(dir + "/one", dir + "/cut");
  std::filesystem::remove_all(dir);
}

TEST_CASE("tune with a requirement no point can meet: infeasible, least-violating point, exit code 3", "[tune][cli][requirements]") {
  const std::string dir = test::temporary_directory("tune-infeasible");
  // No controller settles the pendulum within 1 ms from -30 deg.
  test::write_text(dir + "/s.toml",
                   with_requirements("[requirements]\nsettling_time_x1 = { aggregate = \"max\", max = 0.001 }\n"));
  const auto run = test::run_cli("tune '" + dir + "/s.toml' --quiet --out '" + dir + "/out'");
  CHECK(run.exit_code == 3);
  CHECK_THAT(run.err, Contains("infeasible"));
  CHECK_THAT(run.out, Contains("requirements on the tuning set: infeasible"));
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/out/tuned.json"));
  CHECK(j["status"] == "infeasible");
  CHECK(j["requirements"]["feasible_on_tuning_set"] == false);
  CHECK(j["requirements"].contains("note"));
  const auto& limit = j["requirements"]["tuning_set"]["limits"][0];
  CHECK(limit["holds"] == false);
  CHECK(limit["margin"].get<double>() < 0.0);
  // The gains written are the least-violating point of the history (equal violations:
  // the lower cost; then the earliest).
  std::istringstream history(slurp(dir + "/out/history.csv"));
  std::string line;
  std::getline(history, line);
  double least = 1e300, least_cost = 1e300;
  long least_index = -1;
  while (std::getline(history, line)) {
    std::istringstream row(line);
    std::string index, stage, algorithm, cost, violation;
    std::getline(row, index, ',');
    std::getline(row, stage, ',');
    std::getline(row, algorithm, ',');
    std::getline(row, cost, ',');
    std::getline(row, violation, ',');
    const double v = std::stod(violation), c = std::stod(cost);
    if (v < least || (v == least && c < least_cost)) {
      least = v;
      least_cost = c;
      least_index = std::stol(index);
    }
  }
  CHECK(j["best_evaluation"].get<long>() == least_index);
  CHECK(j["requirements"]["tuning_set"]["total_violation"].get<double>() == Approx(least).epsilon(1e-12));
  std::filesystem::remove_all(dir);
}
