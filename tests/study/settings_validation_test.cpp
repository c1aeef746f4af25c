// Validate() of the typed settings (no TOML involved): the defaults are admissible, and a
// broken field is reported with its key, the rule and the value; the study parser turns
// the same violation into a refusal naming file:line:column.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "fit/fit_settings.hpp"
#include "sim/disturbance.hpp"
#include "sim/reach_settings.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"
#include "tune/pareto_settings.hpp"
#include "tune/tune_settings.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

TEST_CASE("default settings are admissible", "[settings]") {
  CHECK_FALSE(DisturbanceTerm{}.Validate());
  CHECK_FALSE(ReachSettings{}.Validate());
  CHECK_FALSE(FitSettings{}.Validate());
  ParetoSettings pareto;
  pareto.weights = {0.25, 0.75};
  pareto.reference = std::array<double, 2>{10.0, 100.0};
  CHECK_FALSE(pareto.Validate());
}

TEST_CASE("a broken field names its key, rule and value", "[settings]") {
  DisturbanceTerm noise;
  noise.kind = DisturbanceTerm::Kind::noise;
  noise.rms = -0.5;
  auto v = noise.Validate();
  REQUIRE(v);
  CHECK(v->key == "rms");
  CHECK(v->rule == "rms >= 0");
  CHECK(v->value == "-0.5");
  noise.rms = 0.1;
  noise.omega = std::numeric_limits<double>::infinity();
  REQUIRE(noise.Validate());
  CHECK(noise.Validate()->key == "omega");

  ReachSettings reach;
  reach.simulation.eta = 2.0;
  REQUIRE(reach.Validate());
  CHECK(reach.Validate()->rule == "0 < eta <= 0.1");

  FitSettings fit;
  fit.s0_max = fit.s0_min / 2.0;  // both positive: only the cross-key rule breaks
  REQUIRE(fit.Validate());
  CHECK(fit.Validate()->key == "s0_max");
  CHECK(fit.Validate()->rule == "s0_max > s0_min");

  ParetoSettings pareto;
  pareto.weights = {0.5, 0.5};
  pareto.chattering = pareto.speed;
  REQUIRE(pareto.Validate());
  CHECK(pareto.Validate()->key == "chattering");
  pareto.chattering = "no_such_objective";
  CHECK(pareto.Validate()->rule == "an objective name of objectives/objective_catalog");

  TuneSettings tune;  // no free parameter
  REQUIRE(tune.Validate());
  CHECK(tune.Validate()->key == "free");
  tune.free.push_back({"eps1", 1.0, 9.0, false, "here"});
  CHECK(tune.Validate()->key == "free.eps1");  // eliminate: eps1 is set through eps1_share
}

TEST_CASE("the study parser reports a Validate() rule at the key's line", "[settings][study]") {
  const std::string text = "[fit]\npoints = 20\ns0_min = 10.0\ns0_max = 1.0\n";
  try {
    parse_study(text, "v.toml");
    FAIL("accepted");
  } catch (const StudyError& e) {
    CHECK_THAT(std::string(e.what()), Contains("v.toml:4:"));
    CHECK_THAT(std::string(e.what()), Contains("'fit.s0_max'"));
    CHECK_THAT(std::string(e.what()), Contains("s0_max > s0_min"));
  }
}
