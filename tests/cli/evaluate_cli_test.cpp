// `smctune evaluate` end to end: one JSON document with every objective for each law,
// scenarios.csv, metrics.csv and evaluate.json (outside "provenance") written and
// identical at 1 and 2 threads; a refused
// study writes nothing and exits 2.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/study_text.hpp"

using smctune::test::run_cli;
using Catch::Matchers::Contains;

using smctune::test::slurp;

namespace {
}  // namespace

TEST_CASE("evaluate robust-pendulum: JSON, files, thread-count independence", "[cli][evaluate]") {
  const std::string dir = smctune::test::temporary_directory("evaluate");
  const std::string common = "evaluate studies/robust-pendulum.toml --set horizon=1 --law fprl --law pdprl --json";
  const auto one = run_cli(common + " --threads 1 --out '" + dir + "/a'");
  REQUIRE(one.exit_code == 0);
  const auto doc = nlohmann::json::parse(one.out);
  REQUIRE(doc["evaluations"].size() == 2);
  CHECK(doc["scenarios"].get<int>() >= 64);
  for (const auto& e : doc["evaluations"]) {
    CHECK(std::isfinite(e["cost"].get<double>()));
    CHECK(e["aggregated"].contains("chattering_hf_energy"));
    CHECK(e["aggregated"]["settling_time_x1"].contains("cvar90"));
  }
  const auto two = run_cli(common + " --threads 2 --out '" + dir + "/b'");
  REQUIRE(two.exit_code == 0);
  for (const char* f : {"scenarios.csv", "metrics.csv"}) {
    CAPTURE(f);
    const std::string a = slurp(dir + "/a/" + f);
    CHECK_FALSE(a.empty());
    CHECK(a == slurp(dir + "/b/" + f));
  }
  // evaluate.json: identical but for its "provenance" object (which records --threads).
  auto ja = nlohmann::json::parse(slurp(dir + "/a/evaluate.json"));
  auto jb = nlohmann::json::parse(slurp(dir + "/b/evaluate.json"));
  CHECK(ja["provenance"]["threads"] == 1);
  CHECK(jb["provenance"]["threads"] == 2);
  ja.erase("provenance");
  jb.erase("provenance");
  CHECK(ja.dump(2) == jb.dump(2));
  CHECK_THAT(slurp(dir + "/a/metrics.csv"), Contains("law,scenario,status,failed,settling_time_x1"));

  const std::string bad = dir + "/bad.toml";
  std::string text = slurp(std::string(SMCTUNE_SOURCE_DIR) + "/studies/robust-pendulum.toml");
  text.replace(text.find("chattering_tv = { weight"), 13, "chattering_xx");
  // The copy lives elsewhere: its base is the shipped paper study, by absolute path.
  const std::string extends = "extends = \"paper-pendulum.toml\"";
  text.replace(text.find(extends), extends.size(),
               "extends = \"" + std::string(SMCTUNE_SOURCE_DIR) + "/studies/paper-pendulum.toml\"");
  smctune::test::write_text(bad, text);
  const auto refused = run_cli("evaluate '" + bad + "' --out '" + dir + "/c'");
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Contains("bad.toml:"));
  CHECK_THAT(refused.err, Contains("objective.terms.chattering_xx"));
  CHECK_FALSE(std::filesystem::exists(dir + "/c"));
  std::filesystem::remove_all(dir);
}
