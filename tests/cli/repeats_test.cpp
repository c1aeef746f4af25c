// `--repeats R` of tune and pareto (src/cli/repeats.hpp, src/tune/repeat_summary.hpp):
// the first repeat is the run without --repeats, repeat r is the run with --seed S + r
// (the same problem), each repeat's figure in repeats.json is the one its own folder
// holds, and the interval is Student's t of those figures (computed here from the t
// table); the report gets its "Repeats" section; R = 0 is refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/small_tune_study.hpp"
#include "support/study_text.hpp"

using namespace smctune;
using Catch::Matchers::Contains;
using smctune::test::slurp;

namespace {

nlohmann::json json_of(const std::string& path) { return nlohmann::json::parse(slurp(path)); }

nlohmann::json without_provenance(nlohmann::json j) {
  j.erase("provenance");
  return j;
}

}  // namespace

TEST_CASE("tune --repeats 3: repeats are the runs of seeds S, S + 1, S + 2 and their t interval", "[tune][cli][repeats]") {
  const std::string dir = test::temporary_directory("tune-repeats");
  test::write_text(dir + "/s.toml", test::small_tune_study(16, 0));  // [study] seed = 3
  const auto run = [&](const std::string& flags, const std::string& out) {
    const auto r = test::run_cli("tune '" + dir + "/s.toml' " + flags + " --quiet --out '" + dir + "/" + out + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
  };
  run("--repeats 3", "rep");
  run("", "plain");
  run("--seed 5 --no-report", "seed5");
  // The first repeat is the plain run; the third is the run of --seed 5, bit for bit.
  CHECK(without_provenance(json_of(dir + "/rep/tuned.json")) == without_provenance(json_of(dir + "/plain/tuned.json")));
  CHECK(slurp(dir + "/rep/history.csv") == slurp(dir + "/plain/history.csv"));
  CHECK(without_provenance(json_of(dir + "/rep/repeats/seed-5/tuned.json")) ==
        without_provenance(json_of(dir + "/seed5/tuned.json")));

  const nlohmann::json rep = json_of(dir + "/rep/repeats.json");
  REQUIRE(rep["series"].size() == 1);
  const auto& runs = rep["series"][0]["runs"];
  REQUIRE(runs.size() == 3);
  double values[3];
  const char* folders[3] = {"/rep/tuned.json", "/rep/repeats/seed-4/tuned.json", "/rep/repeats/seed-5/tuned.json"};
  for (int i = 0; i < 3; ++i) {
    CHECK(runs[i]["search_seed"] == 3 + i);
    values[i] = json_of(dir + folders[i])["cost"].get<double>();
    CHECK(runs[i]["value"].get<double>() == values[i]);
  }
  CHECK(rep["scenario_seed"] == 3);  // the problem stays
  // Student's t by hand: for 2 degrees of freedom t_p = (2p - 1) / sqrt(2 p (1 - p)) in
  // closed form, 4.302652729749462 at p = 0.975.
  const double mean = (values[0] + values[1] + values[2]) / 3.0;
  double ss = 0.0;
  for (double v : values) ss += (v - mean) * (v - mean);
  const double half = 0.95 / std::sqrt(2.0 * 0.975 * 0.025) * std::sqrt(ss / 2.0) / std::sqrt(3.0);
  const auto& interval = rep["series"][0]["interval"];
  CHECK(interval["mean"].get<double>() == Approx(mean).epsilon(1e-14));
  CHECK(interval["lower_95"].get<double>() == Approx(mean - half).epsilon(1e-12));
  CHECK(interval["upper_95"].get<double>() == Approx(mean + half).epsilon(1e-12));
  CHECK_THAT(slurp(dir + "/rep/report.md"), Contains("## Repeats") && Contains("| pdprl | stages | 3 |") &&
                                                 Contains("--seed 3 --repeats 3 --out DIR"));
  CHECK_THAT(slurp(dir + "/rep/repeats.csv"), Contains("pdprl,stages,4,repeats/seed-4,"));

  const auto zero = test::run_cli("tune '" + dir + "/s.toml' --repeats 0 --quiet --out '" + dir + "/zero'");
  CHECK(zero.exit_code == 2);
  CHECK_FALSE(std::filesystem::exists(dir + "/zero"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("pareto --repeats 2: every (law, method) and law-front hypervolume of both seeds, comparisons within a group",
          "[pareto][cli][repeats]") {
  const std::string dir = test::temporary_directory("pareto-repeats");
  test::write_text(dir + "/p.toml", test::small_tune_study(30, 20) + R"(
[pareto]
laws = ["fprl", "pdprl"]
methods = ["nsga2", "weighted"]
budget = 40
population = 8
weights = [0.2, 0.8]
reference = [3.0, 100000.0]
)");
  const auto r = test::run_cli("pareto '" + dir + "/p.toml' --repeats 2 --quiet --no-report --out '" + dir + "/rep'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json rep = json_of(dir + "/rep/repeats.json");
  CHECK(rep["better"] == "higher");
  CHECK(rep["series"].size() == 2 * 3);  // 2 laws x (2 methods + the law's front)
  const nlohmann::json first = json_of(dir + "/rep/pareto.json");
  const nlohmann::json second = json_of(dir + "/rep/repeats/seed-4/pareto.json");
  CHECK(second["seed"] == 4);
  for (const auto& s : rep["series"]) {
    REQUIRE(s["runs"].size() == 2);
    const bool law_front = s["group"] == "laws";
    const std::string law = law_front ? s["method"] : s["group"], method = law_front ? "all" : s["method"];
    for (int i = 0; i < 2; ++i) {
      const nlohmann::json& doc = i == 0 ? first : second;
      double expected = -1.0;
      if (method == "all") {
        for (const auto& l : doc["laws"])
          if (l["law"] == law) expected = l["hypervolume"].get<double>();
      } else {
        for (const auto& run : doc["runs"])
          if (run["law"] == law && run["method"] == method) expected = run["hypervolume"].get<double>();
      }
      CHECK(s["runs"][i]["value"].get<double>() == expected);
    }
  }
  CHECK(rep["comparisons"].size() == 2 * 1 + 1);  // nsga2 / weighted in each law, fprl / pdprl
  for (const auto& c : rep["comparisons"]) CHECK((c["a_against_b"] == "better" || c["a_against_b"] == "worse" ||
                                                  c["a_against_b"] == "overlapping"));
  std::filesystem::remove_all(dir);
}
