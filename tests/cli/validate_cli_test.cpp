// `smctune validate` end to end on a small tune (1 s horizon, 2 scenarios, 8 evaluations): every
// requirement gets a worst case for the tuned and the baseline gains, consistent with its
// own numbers (margin = -(value - limit) / |limit|, violated iff margin < 0), the search's
// evaluations within the budget, the interval around the sample estimate; the same bytes
// outside the provenance at 1 and 2 threads; the exit code follows the per-scenario rule.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/short_tune_pendulum_study.hpp"
#include "support/study_text.hpp"

using namespace smctune;

TEST_CASE("validate: a worst case per requirement and gain set, consistent and deterministic", "[validate][cli]") {
  const std::string dir = test::temporary_directory("validate");
  test::write_text(dir + "/s.toml",
                   test::short_tune_pendulum_study("validate-check",
                                                   "[validate]\nsamples = 24\nmax_evaluations = 12\ndelay_samples = [0, 2]\n"));
  const auto tuned = test::run_cli("tune '" + dir + "/s.toml' --quiet --no-report --out '" + dir + "/run'");
  INFO(tuned.err);
  REQUIRE((tuned.exit_code == 0 || tuned.exit_code == 3));
  const auto one = test::run_cli("validate '" + dir + "/run' --threads 1 --json");
  INFO(one.err);
  REQUIRE((one.exit_code == 0 || one.exit_code == 3));
  const nlohmann::json v = nlohmann::json::parse(one.out);
  REQUIRE(std::filesystem::exists(dir + "/run/validate.json"));
  REQUIRE(std::filesystem::exists(dir + "/run/validate.md"));
  CHECK(v["requirements"].size() == 9);
  CHECK(v["searched_dimension"] == 8);
  bool tuned_violates = false;
  for (const auto& q : v["requirements"]) {
    const double limit = q["limit"].get<double>();
    for (const char* who : {"tuned", "baseline"}) {
      const auto& w = q[who];
      const double value = w["value"].get<double>(), margin = w["margin"].get<double>();
      const double expected = q["sense"] == "max" ? -(value - limit) / std::abs(limit) : -(limit - value) / std::abs(limit);
      CHECK(margin == Approx(expected).epsilon(1e-12));
      CHECK(w["violated"].get<bool>() == (margin < 0.0));
      CHECK(w["evaluations"].get<int>() <= 24 + 12);
      CHECK(w["found_at_evaluation"].get<int>() >= 1);
      const auto& p = w["violation_probability"];
      CHECK(p["lower95"].get<double>() <= p["estimate"].get<double>());
      CHECK(p["estimate"].get<double>() <= p["upper95"].get<double>());
      const double d = w["coordinates"]["delay_samples"].get<double>();
      CHECK((d == 0.0 || d == 1.0 || d == 2.0));
      if (std::string(who) == "tuned" && q["bounds_every_scenario"].get<bool>() && margin < 0.0) tuned_violates = true;
    }
  }
  CHECK(v["tuned_violates"].get<bool>() == tuned_violates);
  CHECK(one.exit_code == (tuned_violates ? 3 : 0));
  const auto two = test::run_cli("validate '" + dir + "/run' --threads 2 --json");
  nlohmann::json a = v, b = nlohmann::json::parse(two.out);
  a.erase("provenance");
  b.erase("provenance");
  CHECK(a == b);
}

TEST_CASE("validate: a study without requirements is refused", "[validate][cli]") {
  const std::string dir = test::temporary_directory("validate-refused");
  test::write_text(dir + "/s.toml", "[study]\nname = \"none\"\n[tune]\nlaw = \"pdprl\"\n[tune.free]\nk = { lower = 1.0, upper = 3.0 }\n"
                                    "[[tune.stage]]\nalgorithm = \"LN_BOBYQA\"\nmax_evaluations = 2\n");
  const auto r = test::run_cli("validate '" + dir + "/s.toml' --out '" + dir + "/out'");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("requirements") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/out/validate.json"));
}
