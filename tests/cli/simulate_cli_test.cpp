// `smctune simulate` end to end on the shipped paper study: every law completes, brings
// pendulum and cart to rest within the horizon, with finite metrics; --json prints one
// document; --set reaches the simulation.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"

using smctune::test::run_cli;

TEST_CASE("simulate paper-pendulum: all three laws complete with finite metrics", "[cli][simulate]") {
  const std::string out = smctune::test::temporary_directory("simulate");
  const auto run = run_cli("simulate studies/paper-pendulum.toml --json --out '" + out + "'");
  REQUIRE(run.exit_code == 0);
  const auto doc = nlohmann::json::parse(run.out);  // exactly one JSON document
  REQUIRE(doc.is_array());
  REQUIRE(doc.size() == 3);
  std::vector<std::string> laws;
  for (const auto& r : doc) {
    laws.push_back(r["law"]);
    INFO(r.dump());
    CHECK(r["status"] == "completed");
    REQUIRE(r["final_state"].size() == 4);
    for (const auto& v : r["final_state"]) CHECK(std::isfinite(v.get<double>()));
    for (const auto& [k, v] : r["metrics"].items()) CHECK(std::isfinite(v.get<double>()));
    for (const char* key : {"settling_time_x1", "settling_time_x3", "overshoot_x1", "chattering_tv", "chattering_energy",
                            "effort", "max_abs_u", "first_reaching_time_s1", "sustained_reaching_time_s1",
                            "observer_rms_error"})
      CHECK(r["metrics"].contains(key));
    // The chosen gamma1, gamma2, p, phi_s bring both subsystems to rest within 10 s.
    CHECK(r["metrics"]["settling_time_x1"].get<double>() < 10.0);
    CHECK(r["metrics"]["settling_time_x3"].get<double>() < 10.0);
    CHECK(std::abs(r["final_state"][0].get<double>()) < 0.02 * M_PI / 3);
  }
  CHECK(laws == std::vector<std::string>{"fprl", "dprl", "pdprl"});
  CHECK(std::filesystem::exists(out + "/simulate.json"));
  std::filesystem::remove_all(out);
}

TEST_CASE("simulate --law, --set and --trajectory", "[cli][simulate]") {
  const std::string out = smctune::test::temporary_directory("simulate-set");
  const auto a = run_cli("simulate studies/paper-pendulum.toml --law dprl --json --out '" + out + "'");
  const auto b = run_cli("simulate studies/paper-pendulum.toml --law dprl --set lambda1=3 --set Ts=5e-4 --json --trajectory --out '" + out + "'");
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  REQUIRE(ja.size() == 1);
  CHECK(ja[0]["law"] == "dprl");
  CHECK(ja[0]["metrics"]["effort"] != jb[0]["metrics"]["effort"]);
  CHECK(std::filesystem::exists(out + "/trajectory_dprl.csv"));
  std::filesystem::remove_all(out);
}
