// The [tune] section and the search space: the continuity constraint holds exactly by
// construction under `eliminate`, the fixed-time eliminations hold exactly, `equality`
// is refused for algorithms that cannot take it (naming those that can), and every
// refusal names file:line, key and rule.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <string>

#include "study/study.hpp"
#include "util/study_error.hpp"
#include "tune/constraint_residuals.hpp"
#include "tune/parameter_space.hpp"
#include "tune/tune_settings.hpp"
#include "support/study_text.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

using smctune::test::line_of;

namespace {

const std::string kController = R"([study]
name = "space"
[controller]
laws = ["pdprl"]
k = 2.0
k1 = 2.0
k2 = 6.0
eps1 = 5.0
eps2 = 5.0
alpha1 = 0.3
alpha2 = 1.7
beta1 = 1.6
beta2 = 0.4
)";

const std::string kAllGains = R"(
[tune.free]
k = { lower = 0.1, upper = 40.0, log = true }
k1 = { lower = 0.1, upper = 40.0, log = true }
k2 = { lower = 0.1, upper = 40.0, log = true }
eps1_share = { lower = 0.001, upper = 0.999 }
alpha1 = { lower = 0.05, upper = 0.95 }
beta2 = { lower = 0.05, upper = 0.95 }
lambda1 = { lower = 0.5, upper = 20.0 }
[[tune.stage]]
algorithm = "LN_BOBYQA"
max_evaluations = 10
)";

// A [tune] refusal: the key is named inside [tune].
void expect_refused(const std::string& text, const std::string& key, const std::string& rule, const std::string& needle) {
  smctune::test::expect_refused(text, "tune." + key, rule, needle);
}

struct Built {
  Study study;
  TuneSettings settings;
  ParameterSpace space;
};

Built build(const std::string& text) {
  Study study = parse_study(text, "x.toml");
  TuneSettings settings = study.tune.value();
  ParameterSpace space = ParameterSpace::build(study.controller, study.fixed_time, settings);
  return {std::move(study), std::move(settings), std::move(space)};
}

}  // namespace

TEST_CASE("eliminate: continuity residual exactly 0 and eps2 > 0 over the whole box", "[tune][space]") {
  const Built b = build(kController + "[tune]\nconstraint = \"eliminate\"\nfixed_time = true\n" + kAllGains);
  REQUIRE(b.space.dimension() == 7);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<double> y(b.space.dimension());
    for (double& v : y) v = unit(rng);
    if (trial < 2) std::fill(y.begin(), y.end(), trial == 0 ? 0.0 : 1.0);  // the corners
    const ControllerSpec c = b.space.controller(y);
    INFO("trial " << trial << " k " << c.gains.k << " k1 " << c.gains.k1 << " k2 " << c.gains.k2 << " eps1 "
                  << c.gains.eps1);
    REQUIRE(continuity_residual(c.gains) == 0.0);
    // The study parser's own arithmetic, and the other association, agree.
    REQUIRE(c.gains.k + c.gains.k1 + c.gains.k2 - c.gains.eps1 - c.gains.eps2 == 0.0);
    REQUIRE(c.gains.eps2 > 0.0);
    REQUIRE(c.gains.eps1 > 0.0);
    REQUIRE(fixed_time_alpha_residual(c.gains) == 0.0);
    REQUIRE(fixed_time_beta_residual(c.gains) == 0.0);
    REQUIRE(c.gains.alpha2 > 1.0);
    REQUIRE(c.gains.beta1 > 1.0);
    REQUIRE(c.gains.alpha1 < 1.0);
  }
}

TEST_CASE("a tuned point written back as a study passes the parser's continuity check", "[tune][space]") {
  const Built b = build(kController + "[tune]\n" + kAllGains);
  const ControllerSpec c = b.space.controller(std::vector<double>{0.37, 0.81, 0.05, 0.123456789, 0.5, 0.5, 0.2});
  Study s = b.study;
  s.controller = c;
  CHECK_NOTHROW(validate_study(s));
}

TEST_CASE("coordinates map the unit box onto the bounds, linear or log, and back", "[tune][space]") {
  const SpaceCoordinate lin{"lambda1", 0.5, 20.0, false};
  const SpaceCoordinate lg{"k", 0.1, 40.0, true};
  CHECK(lin.value(0.0) == 0.5);
  CHECK(lin.value(1.0) == 20.0);
  CHECK(lin.value(0.5) == Approx(10.25));
  CHECK(lg.value(0.0) == Approx(0.1));
  CHECK(lg.value(1.0) == Approx(40.0));
  CHECK(lg.value(0.5) == Approx(2.0));  // geometric mean of 0.1 and 40
  for (double y : {0.0, 0.1, 0.33, 0.9, 1.0}) {
    CHECK(lin.decision(lin.value(y)) == Approx(y).margin(1e-12));
    CHECK(lg.decision(lg.value(y)) == Approx(y).margin(1e-12));
  }
  CHECK(lin.decision(100.0) == 1.0);  // clamped
}

TEST_CASE("the baseline's decision reproduces its gains and eps1 share", "[tune][space]") {
  const Built b = build(kController + "[tune]\n" + kAllGains);
  const auto y = b.space.decision(b.space.baseline());
  const ControllerSpec c = b.space.controller(y);
  CHECK(c.gains.k == Approx(2.0));
  CHECK(c.gains.k2 == Approx(6.0));
  CHECK(c.gains.eps1 == Approx(5.0));
  CHECK(c.gains.eps2 == Approx(5.0));
  CHECK(c.surfaces.lambda1 == Approx(5.0));
}

TEST_CASE("fixed values override the controller, unsearched eps1 keeps the baseline share", "[tune][space]") {
  const Built b = build(kController + R"([tune]
[tune.free]
k2 = { lower = 1.0, upper = 20.0 }
[tune.fixed]
gamma1 = 1.4
[[tune.stage]]
algorithm = "LN_SBPLX"
)");
  const ControllerSpec c = b.space.controller(std::vector<double>{1.0});
  CHECK(c.surfaces.gamma1 == 1.4);
  CHECK(c.gains.k2 == 20.0);
  CHECK(c.gains.eps1 == Approx(0.5 * 24.0));
  CHECK(continuity_residual(c.gains) == 0.0);
}

TEST_CASE("equality is refused before running for an algorithm that cannot take it", "[tune][settings]") {
  const std::string text = kController + R"([tune]
constraint = "equality"
[tune.free]
eps1 = { lower = 0.5, upper = 20.0 }
eps2 = { lower = 0.5, upper = 20.0 }
[[tune.stage]]
algorithm = "LN_BOBYQA"
)";
  expect_refused(text, "stage[0].algorithm", "accepts an equality constraint", "[[tune.stage]]");
  try {
    parse_study(text, "x.toml");
  } catch (const StudyError& e) {
    const std::string m = e.what();
    for (const char* name : {"GN_ISRES", "LN_COBYLA", "AUGLAG", "AUGLAG_EQ"}) CHECK_THAT(m, Contains(name));
    CHECK_THAT(m, Contains("got LN_BOBYQA"));
  }
  for (const char* ok : {"GN_ISRES", "LN_COBYLA"}) {
    std::string accepted = text;
    accepted.replace(accepted.find("LN_BOBYQA"), 9, ok);
    CHECK_NOTHROW(build(accepted));
  }
  std::string auglag = text;
  auglag.replace(auglag.find("\"LN_BOBYQA\""), 11, "\"AUGLAG\"\nlocal = \"LN_BOBYQA\"");
  CHECK_NOTHROW(build(auglag));
}

TEST_CASE("bad [tune] input is refused with file:line, key, rule and value", "[tune][settings]") {
  const std::string stage = "[[tune.stage]]\nalgorithm = \"LN_BOBYQA\"\n";
  expect_refused(kController + "[tune]\n[tune.free]\nalpha1 = { lower = 0.1, upper = 1.2 }\n" + stage,
                 "free.alpha1.upper", "0 < alpha1 < 1", "upper = 1.2");
  expect_refused(kController + "[tune]\n[tune.free]\nk = { lower = 3.0, upper = 2.0 }\n" + stage, "free.k.upper",
                 "lower < upper", "k = {");
  expect_refused(kController + "[tune]\n[tune.free]\neps1 = { lower = 1.0, upper = 2.0 }\n" + stage, "free.eps1",
                 "eps1_share", "eps1 = {");
  expect_refused(kController + "[tune]\n[tune.free]\nzeta = { lower = 1.0, upper = 2.0 }\n" + stage, "free.zeta",
                 "tunable controller parameter", "zeta = {");
  expect_refused(kController + "[tune]\n[tune.free]\nk = { lower = 1.0, upper = 2.0 }\n[[tune.stage]]\nalgorithm = \"GN_FOO\"\n",
                 "stage[0].algorithm", "one of {GN_DIRECT_L", "GN_FOO");
  expect_refused(kController + "[tune]\n[tune.free]\nk = { lower = 1.0, upper = 2.0 }\n[[tune.stage]]\nalgorithm = \"GN_MLSL_LDS\"\n",
                 "stage[0].local", "needs a local optimiser", "[[tune.stage]]");
  expect_refused(kController + "[tune]\nfixed_time = true\n[tune.free]\nalpha2 = { lower = 1.1, upper = 1.9 }\n" + stage,
                 "free.alpha2", "alpha2 = 2 - alpha1", "alpha2 = {");
  expect_refused(kController + "[tune]\nspeed = 3\n[tune.free]\nk = { lower = 1.0, upper = 2.0 }\n" + stage, "speed",
                 "unknown key in [tune]", "speed = 3");
  expect_refused(kController + "[tune]\n[tune.free]\nk = { lower = -1.0, upper = 2.0, log = true }\n" + stage,
                 "free.k.lower", "k > 0", "k = {");
}

TEST_CASE("fixed_time from [controller] forbids searching alpha2", "[tune][space]") {
  const std::string text = kController + "fixed_time = true\n" + R"([tune]
[tune.free]
alpha2 = { lower = 1.1, upper = 1.9 }
[[tune.stage]]
algorithm = "LN_BOBYQA"
)";
  // [controller] comes first in kController; put fixed_time there.
  std::string moved = text;
  moved.erase(moved.find("fixed_time = true\n"), 18);
  moved.insert(moved.find("laws = "), "fixed_time = true\n");
  Study study = parse_study(moved, "x.toml");
  const TuneSettings settings = study.tune.value();
  CHECK_THROWS_AS(ParameterSpace::build(study.controller, study.fixed_time, settings), StudyError);
}
