// The Pareto sweep: the dominance filter against an independent sort-and-scan on random
// points; `smctune pareto` end to end on a tiny study (one tune per weight, the front
// flags consistent with the points, files written); bad [pareto] input refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "study/study.hpp"
#include "study/study_error.hpp"
#include "support/cli_runner.hpp"
#include "tune/pareto_sweep.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

TEST_CASE("non_dominated equals a sort-and-scan front on random points", "[pareto]") {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> coord(0, 20);  // integers: ties and duplicates happen
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<std::pair<double, double>> pts(1 + trial % 17);
    for (auto& p : pts) p = {coord(rng), coord(rng)};
    // Sort by (x, y); a point is on the front iff its y is below every y seen at a smaller x,
    // or equal to the minimum at the same x without a smaller x point at that y... done
    // simply: sort, then keep the running minimum of y over strictly smaller x.
    std::vector<std::size_t> idx(pts.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return pts[a] < pts[b]; });
    std::vector<bool> expected(pts.size(), false);
    double best_y = 1e300;
    for (std::size_t k = 0; k < idx.size();) {
      std::size_t end = k;
      while (end < idx.size() && pts[idx[end]].first == pts[idx[k]].first) ++end;
      const double y_min_here = pts[idx[k]].second;  // sorted: first of the group has the least y
      for (std::size_t m = k; m < end; ++m)
        expected[idx[m]] = pts[idx[m]].second == y_min_here && y_min_here < best_y;
      best_y = std::min(best_y, y_min_here);
      k = end;
    }
    const auto front = non_dominated(pts);
    std::vector<bool> got(pts.size(), false);
    for (auto i : front) got[i] = true;
    CHECK(got == expected);
  }
}

TEST_CASE("pareto settings are validated", "[pareto]") {
  const auto refused = [](const std::string& text, const std::string& rule) {
    try {
      parse_study("[pareto]\n" + text, "p.toml");
      FAIL("accepted " << text);
    } catch (const StudyError& e) {
      CHECK_THAT(std::string(e.what()), Contains("p.toml:"));
      CHECK_THAT(std::string(e.what()), Contains(rule));
    }
  };
  refused("weights = [0.2, 1.5]", "0 <= weight <= 1");
  refused("weights = [0.5]", "at least 2 numbers");
  refused("weights = [0.1, 0.9]\nspeed = \"fastness\"", "an objective name");
  refused("weights = [0.1, 0.9]\nfoo = 1", "unknown key in [pareto]");
  CHECK(parse_study("[pareto]\nweights = [0.0, 1.0]", "p.toml").pareto.value().speed == "settling_time_x1");
}

TEST_CASE("smctune pareto runs one tune per weight and flags the front", "[pareto][cli]") {
  const std::string dir = test::temporary_directory("pareto");
  test::write_text(dir + "/p.toml", R"([study]
name = "tiny-pareto"
seed = 2
[initial]
x1_deg = -30.0
[simulation]
horizon = 3.0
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
beta2 = { lower = 0.2, upper = 0.9 }
lambda1 = { lower = 1.0, upper = 10.0, log = true }
[[tune.stage]]
algorithm = "LN_BOBYQA"
max_evaluations = 25
[pareto]
weights = [0.0, 0.5, 1.0]
)");
  const auto run = test::run_cli("pareto '" + dir + "/p.toml' --out '" + dir + "/out' --quiet --json");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["points"].size() == 3);
  std::vector<std::pair<double, double>> pts;
  for (const auto& p : doc["points"]) pts.emplace_back(p["speed"].get<double>(), p["chattering"].get<double>());
  const auto front = non_dominated(pts);
  for (std::size_t i = 0; i < pts.size(); ++i)
    CHECK(doc["points"][i]["non_dominated"].get<bool>() == (std::find(front.begin(), front.end(), i) != front.end()));
  CHECK_FALSE(front.empty());
  for (const char* f : {"/out/pareto.json", "/out/pareto.csv", "/out/w_00/tuned.json", "/out/w_02/tuned.json"})
    CHECK(std::filesystem::exists(dir + f));
  std::filesystem::remove_all(dir);
}
