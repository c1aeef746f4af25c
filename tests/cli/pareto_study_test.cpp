// `smctune pareto` end to end on a tiny study (two laws, four methods, small budgets):
// each run's front equals the brute-force non-dominated filter of the feasible points in
// its evaluation log; its hypervolume equals the staircase area computed here; the
// paper's points and the verdict are present; same seed => byte-identical pareto.json and
// pareto.csv at 1 and 2 threads and after --resume; bad [pareto] input refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "report/evaluation_log.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"
#include "support/cli_runner.hpp"
#include "support/small_tune_study.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

std::string tiny_pareto_study() {
  return test::small_tune_study(30, 20) + R"(
[tune.free.r1]
lower = 0.1
upper = 0.9
[requirements]
chattering_tv = { aggregate = "mean", max = { baseline = 1.5 } }
[pareto]
laws = ["fprl", "pdprl"]
budget = 24
population = 8
epsilon_points = 2
weights = [0.2, 0.8]
reference = [3.0, 100000.0]
)";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// Area dominated by a staircase inside [0, r1] x [0, r2], over the box (points sorted by
// the first objective, each strictly inside the box, none dominated).
double staircase(std::vector<std::pair<double, double>> front, double r1, double r2) {
  std::sort(front.begin(), front.end());
  double area = 0.0, ceiling = r2;
  for (const auto& [f1, f2] : front) {
    if (!(f1 < r1 && f2 < r2)) continue;
    if (f2 >= ceiling) continue;
    area += (r1 - f1) * (ceiling - f2);
    ceiling = f2;
  }
  return area / (r1 * r2);
}

}  // namespace

TEST_CASE("pareto settings are validated", "[pareto]") {
  const auto refused = [](const std::string& text, const std::string& rule) {
    try {
      parse_study("[pareto]\nreference = [1.0, 1.0]\n" + text, "p.toml");
      FAIL("accepted " << text);
    } catch (const StudyError& e) {
      CHECK_THAT(std::string(e.what()), Contains("p.toml:"));
      CHECK_THAT(std::string(e.what()), Contains(rule));
    }
  };
  refused("weights = [0.2, 1.5]", "0 <= weight <= 1");
  refused("weights = [0.5]", "at least 2 numbers");
  refused("speed = \"fastness\"", "an objective name");
  refused("foo = 1", "unknown key in [pareto]");
  refused("laws = [\"smc\"]", "one of fprl, dprl, pdprl");
  refused("methods = [\"nsga3\"]", "one of nsga2, moead, epsilon, weighted");
  refused("methods = [\"nsga2\", \"nsga2\"]", "each method once");
  refused("population = 10", "a multiple of 4");
  refused("budget = 10", "two generations of the population");
  try {
    parse_study("[pareto]\nweights = [0.1, 0.9]", "p.toml");
    FAIL("accepted a [pareto] without a reference point");
  } catch (const StudyError& e) {
    CHECK_THAT(std::string(e.what()), Contains("pareto.reference"));
  }
  const Study s = parse_study("[pareto]\nreference = [2.0, 3.0]", "p.toml");
  CHECK(s.pareto.value().speed == "settling_time_x1");
  CHECK(s.pareto->methods.size() == 4);
  CHECK(s.pareto->laws.size() == 3);
}

TEST_CASE("smctune pareto: fronts from the logs, hypervolumes, paper points, same bytes at 1 and 2 threads and on resume",
          "[pareto][cli]") {
  const std::string dir = test::temporary_directory("pareto");
  test::write_text(dir + "/p.toml", tiny_pareto_study());
  const auto one = test::run_cli("pareto '" + dir + "/p.toml' --out '" + dir + "/one' --quiet --threads 1");
  INFO(one.err);
  REQUIRE(one.exit_code == 0);
  CHECK_THAT(one.out, Contains("verdict on"));
  const auto doc = nlohmann::json::parse(slurp(dir + "/one/pareto.json"));
  REQUIRE(doc["runs"].size() == 8);
  const std::size_t limits = doc["requirements"]["limits"].size();
  REQUIRE(limits == 1);
  for (const auto& run : doc["runs"]) {
    const std::string name = run["law"].get<std::string>() + "_" + run["method"].get<std::string>();
    INFO(name);
    CHECK(run["evaluations"].get<long>() <= 24);
    CHECK(run["evaluations"].get<long>() >= 12);
    // The front, recomputed from the log: feasible (g <= 0) and not dominated by any
    // other feasible logged point.
    const auto records = read_evaluation_log(dir + "/one/" + name + ".log");
    CHECK(static_cast<long>(records.size()) == run["evaluations"].get<long>());
    std::vector<std::pair<double, double>> feasible;
    for (const auto& r : records)
      if (r.objectives[2] <= 0.0) feasible.emplace_back(r.objectives[0], r.objectives[1]);
    std::vector<std::pair<double, double>> expected;
    for (const auto& a : feasible) {
      const bool dominated = std::any_of(feasible.begin(), feasible.end(), [&](const auto& b) {
        return b.first <= a.first && b.second <= a.second && b != a;
      });
      if (!dominated) expected.push_back(a);
    }
    std::vector<std::pair<double, double>> got;
    for (const auto& p : run["front"]) {
      got.emplace_back(p["speed"].get<double>(), p["chattering"].get<double>());
      CHECK(p["feasible"].get<bool>());
      CHECK(p["margins"].size() == limits);
      CHECK(p.contains("heldout"));
      CHECK(p["gains"].contains("lambda1"));
    }
    std::sort(expected.begin(), expected.end());
    CHECK(got == expected);  // the front is written in ascending speed
    CHECK(run["hypervolume"].get<double>() == Approx(staircase(expected, 3.0, 100000.0)).epsilon(1e-12));
    CHECK(run["hypervolume_curve"].back()[1].get<double>() == run["hypervolume"].get<double>());
  }
  for (const auto& law : doc["laws"]) {
    CHECK(law["paper"].contains("speed"));
    CHECK(law["paper"]["feasible"].get<bool>() == true);  // 1.5 x the PDPRL's chattering: the paper's PDPRL and FPRL meet it
  }
  CHECK(doc["verdict"].contains("outcome"));
  for (const char* f : {"pareto.csv", "pareto_paper.csv", "hypervolume.csv", "pareto.png", "pareto.svg", "hypervolume.png"})
    CHECK(std::filesystem::exists(dir + "/one/" + f));

  const auto two = test::run_cli("pareto '" + dir + "/p.toml' --out '" + dir + "/two' --quiet --threads 2");
  INFO(two.err);
  REQUIRE(two.exit_code == 0);
  CHECK(slurp(dir + "/one/pareto.json") == slurp(dir + "/two/pareto.json"));
  CHECK(slurp(dir + "/one/pareto.csv") == slurp(dir + "/two/pareto.csv"));

  // Resume of a finished run replays every log and writes the same bytes.
  const auto again = test::run_cli("pareto '" + dir + "/p.toml' --out '" + dir + "/two' --quiet --resume");
  INFO(again.err);
  REQUIRE(again.exit_code == 0);
  CHECK(slurp(dir + "/one/pareto.json") == slurp(dir + "/two/pareto.json"));
  std::filesystem::remove_all(dir);
}
