// `smctune fit` end to end on studies/fit-reaching.toml: fit.json has the issue-5 figures
// within their targets, the figure and its data are written beside it, and a bad [fit]
// section is refused with nothing written.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "report/reaching_fit_report.hpp"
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
  // zdot = exact, d = 0: s1' = -R(s1) holds up to the zero-order hold, so from 15 and 30
  // degrees (scenarios 2..5) the closed loop reaches within 2 ms of the 1-D prediction.
  for (const auto& r : doc["closed_loop"]["runs"]) {
    const auto scenario = r["scenario"].get<int>();
    if (scenario < 2 || scenario > 5) continue;
    INFO(r.dump());
    REQUIRE(r["gap"].is_number());
    CHECK(std::abs(r["gap"].get<double>()) < 2e-3);
  }
  // The surrogate round-trips through fit.json for the tuner.
  const auto model = smctune::surrogate_from_fit_json(doc, smctune::SurrogateStructure::outer_exact);
  REQUIRE(model.has_value());
  CHECK(model->c[0] == doc["surrogate"]["models"][1]["c"][0].get<double>());
  CHECK(smctune::surrogate_reach_time(*model, smctune::ReachingGains{}) == Approx(sup).epsilon(0.15));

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
