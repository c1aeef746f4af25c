// `smctune fit` end to end on studies/fit-reaching.toml: fit.json has the issue-5 figures
// within their targets, the figure and its data are written beside it, and a bad [fit]
// section is refused with nothing written.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"

using smctune::test::run_cli;

TEST_CASE("fit fit-reaching writes fit.json, the data and the figure", "[cli][fit]") {
  const std::string out = smctune::test::temporary_directory("fit");
  const auto run = run_cli("fit studies/fit-reaching.toml --json --out '" + out + "'");
  REQUIRE(run.exit_code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  std::ifstream file(out + "/fit.json");
  REQUIRE(file);
  CHECK(nlohmann::json::parse(file) == doc);  // stdout is the file's document

  REQUIRE(doc["laws"].size() == 3);
  for (const auto& law : doc["laws"]) {
    INFO(law["law"]);
    CHECK(law["model"]["usable"] == true);
    CHECK(law["model"]["max_relative_residual"].get<double>() < 0.02);
    for (const auto& p : law["model"]["parameters"]) CHECK(std::isfinite(p["value"].get<double>()));
    for (const auto& s : law["simulated"]) CHECK(std::abs(s["relative_difference"].get<double>()) < 1e-3);
    CHECK(law["supremum"].is_null() == (law["law"] == "fprl"));
  }
  const auto& pdprl = doc["laws"][2];
  CHECK(pdprl["law"] == "pdprl");
  const double sup = pdprl["supremum"].get<double>();
  CHECK(pdprl["bound_terms"]["closed_form_supremum"].get<double>() == Approx(sup).epsilon(1e-10));
  CHECK(pdprl["bound"].get<double>() >= sup);
  CHECK(pdprl["printed_bound"].get<double>() > pdprl["bound"].get<double>());

  const auto& surrogate = doc["surrogate"];
  CHECK(surrogate["bound_tightness"]["violations"] == 0);
  CHECK(surrogate["bound_tightness"]["min_ratio"].get<double>() >= 1.0);
  REQUIRE(surrogate["models"].size() == 2);
  CHECK(surrogate["models"][1]["structure"] == "outer_exact");
  CHECK(surrogate["models"][1]["r2_holdout"].get<double>() >= 0.99);

  REQUIRE(doc["closed_loop"].is_object());
  CHECK(doc["closed_loop"]["runs"].size() == 3 * 8);
  CHECK(doc["closed_loop"]["largest_gap"].is_object());

  for (const char* name : {"reaching_time.gp", "reaching_time_pdprl.csv", "reaching_time_pdprl_simulated.csv"})
    CHECK(std::filesystem::exists(out + "/" + name));
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    CHECK(std::filesystem::file_size(out + "/reaching_time.png") > 10000);
    CHECK(std::filesystem::file_size(out + "/reaching_time.svg") > 10000);
  }
  std::filesystem::remove_all(out);
}

TEST_CASE("fit refuses a bad [fit] section and writes nothing", "[cli][fit]") {
  const std::string dir = smctune::test::temporary_directory("fit-bad");
  smctune::test::write_text(dir + "/bad.toml", "[study]\nname = \"bad\"\n[fit]\npoints = 3\n");
  const auto run = run_cli("fit '" + dir + "/bad.toml' --out '" + dir + "/out'");
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("fit.points") && Catch::Contains("bad.toml:4"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
  std::filesystem::remove_all(dir);
}
