// `smctune reach` end to end: the JSON record {"law","s0","exact","simulated","sup"}
// checked against closed forms computed here (not by the library), the study's cases,
// and the refusals (bad --s0, a [reach] key out of range).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"

using smctune::test::run_cli;

TEST_CASE("reach --law fprl --s0 X --json matches the FPRL closed form, sup null", "[cli][reach]") {
  const auto run = run_cli("reach --law fprl --s0 5 --json --set k=3");
  REQUIRE(run.exit_code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc.is_object());
  CHECK(doc["law"] == "fprl");
  CHECK(doc["s0"].get<double>() == 5.0);
  CHECK(doc["sup"].is_null());
  // T = ln(1 + (k/k2) s0^(1-r1)) / (k (1-r1)) with k = 3 (--set), k2 = 6, r1 = 0.4.
  const double closed = std::log1p(3.0 / 6.0 * std::pow(5.0, 0.6)) / (3.0 * 0.6);
  CHECK(doc["exact"].get<double>() == Approx(closed).epsilon(1e-9));
  CHECK(doc["simulated"].get<double>() == Approx(closed).epsilon(1e-3));
}

TEST_CASE("reach --law dprl: the supremum is the Beta-function closed form", "[cli][reach]") {
  const auto run = run_cli("reach --law dprl --s0 1e6 --json");
  REQUIRE(run.exit_code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  // int_0^inf ds/(k1 s^r + k2 s^r1), k1 = 2, k2 = 6, r = 2, r1 = 0.4, m = r - r1.
  const double m = 1.6, q = 0.4;
  const double sup = std::pow(6.0 / 2.0, (1 - q) / m) / 6.0 * std::numbers::pi / (m * std::sin(std::numbers::pi * (1 - q) / m));
  CHECK(doc["sup"].get<double>() == Approx(sup).epsilon(1e-9));
  CHECK(doc["exact"].get<double>() < sup);
  CHECK(doc["simulated"].get<double>() == Approx(doc["exact"].get<double>()).epsilon(1e-3));
}

TEST_CASE("reach paper-reaching prints every Fig. 4 case", "[cli][reach]") {
  const auto run = run_cli("reach studies/paper-reaching.toml --json");
  REQUIRE(run.exit_code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc.is_array());
  REQUIRE(doc.size() == 9);  // 3 laws x s0 = 1, 5, 50
  for (const auto& r : doc) {
    INFO(r.dump());
    CHECK(std::abs(r["simulated"].get<double>() - r["exact"].get<double>()) <= 1e-3 * r["exact"].get<double>());
    CHECK(r["sup"].is_null() == (r["law"] == "fprl"));
    if (!r["sup"].is_null()) CHECK(r["exact"].get<double>() < r["sup"].get<double>());
  }
  // PDPRL at s0 = 1: the exact pieces (17) from 1 to 1/e plus (19) from 1/e to 0.
  const double e = 0.6, t3 = std::exp(-e) / (10.0 * e);
  const double t2 = (std::atan(1.0) - std::atan(std::exp(-e))) / (5.0 * e);
  CHECK(doc[6]["law"] == "pdprl");
  CHECK(doc[6]["exact"].get<double>() == Approx(t2 + t3).epsilon(1e-9));
}

TEST_CASE("reach refuses bad input with a non-zero exit and a message naming the key", "[cli][reach]") {
  const auto no_s0 = run_cli("reach --law pdprl");
  CHECK(no_s0.exit_code == 2);
  CHECK_THAT(no_s0.err, Catch::Contains("--s0"));
  const auto broken = run_cli("reach --law pdprl --s0 1 --set k=3");  // continuity violated
  CHECK(broken.exit_code == 2);
  const std::string dir = smctune::test::temporary_directory("reach");
  smctune::test::write_text(dir + "/bad.toml", "[reach]\ns0 = [1.0]\neta = 2.0\n");
  const auto bad = run_cli("reach '" + dir + "/bad.toml' --json");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("reach.eta") && Catch::Contains("bad.toml:3"));
  CHECK(bad.out.empty());
}
