// Study files and --set: the paper study loads with the paper's values; every refusal
// names the place (file:line), the key and the rule.
#include <catch2/catch.hpp>

#include <filesystem>
#include <numbers>
#include <string>

#include "study/study.hpp"
#include "util/study_error.hpp"
#include "support/cli_runner.hpp"
#include "support/study_text.hpp"
#include "sim/plant_registry.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

using smctune::test::line_of;
using smctune::test::expect_refused;

namespace {

const std::string kValid = R"([study]
name = "t"
[initial]
x1_deg = -60.0
[controller]
laws = ["fprl", "dprl", "pdprl"]
k = 2.0
k1 = 2.0
k2 = 6.0
eps1 = 5.0
eps2 = 5.0
alpha1 = 0.3
gamma1 = 1.2
p = 0.5
)";

// Replaces the line starting with `key =` in kValid (or appends to [controller]).
std::string with_line(const std::string& key, const std::string& line) {
  std::string text = kValid;
  const auto pos = text.find("\n" + key + " = ");
  if (pos == std::string::npos) return text + line + "\n";
  const auto end = text.find('\n', pos + 1);
  return text.substr(0, pos + 1) + line + text.substr(end);
}

}  // namespace

TEST_CASE("paper-pendulum.toml holds the paper's parameters", "[study]") {
  const Study s = load_study(std::string(SMCTUNE_SOURCE_DIR) + "/studies/paper-pendulum.toml");
  CHECK(s.name == "paper-pendulum");
  CHECK(s.x0[0] == Approx(-std::numbers::pi / 3));
  CHECK(plant_parameter(s.plant, "L") == 0.5);
  CHECK(plant_parameter(s.plant, "m1") == 0.05);
  CHECK(s.controller.gains.k2 == 6.0);
  CHECK(s.controller.gains.beta1 == 1.6);
  CHECK(s.controller.surfaces.lambda2 == 0.8);
  CHECK(s.controller.observer_gains.obs_a == 0.6);
  CHECK(s.laws.size() == 3);
  CHECK(s.simulation.Ts == 1e-3);
}

TEST_CASE("refusals name file:line, key and rule", "[study][refusal]") {
  SECTION("unknown key") { expect_refused(kValid + "gamma3 = 1.2\n", "controller.gamma3", "unknown key", "gamma3"); }
  SECTION("unknown section") { expect_refused(kValid + "[nonsense]\nx = 1\n", "nonsense", "known sections", "[nonsense]"); }
  SECTION("wrong type") { expect_refused(with_line("gamma1", "gamma1 = \"big\""), "controller.gamma1", "expected a number", "gamma1 ="); }
  SECTION("wrong type of list") { expect_refused(with_line("laws", "laws = \"pdprl\""), "controller.laws", "expected an array of strings", "laws ="); }
  SECTION("alpha1 outside (0,1)") { expect_refused(with_line("alpha1", "alpha1 = 1.3"), "controller.alpha1", "0 < alpha1 < 1", "alpha1 ="); }
  SECTION("gamma1 outside (1,2)") { expect_refused(with_line("gamma1", "gamma1 = 2.0"), "controller.gamma1", "1 < gamma1 < 2", "gamma1 ="); }
  SECTION("p outside (0,1)") { expect_refused(with_line("p", "p = 1.5"), "controller.p", "0 < p < 1", "p ="); }
  SECTION("non-positive gain") { expect_refused(with_line("k1", "k1 = -2.0"), "controller.k1", "k1 > 0", "k1 ="); }
  SECTION("zero gain") { expect_refused(kValid + "lambda2 = 0.0\n", "controller.lambda2", "lambda2 > 0", "lambda2 ="); }
  SECTION("beta2, alpha2, beta1 ranges") {
    expect_refused(kValid + "beta2 = 1.2\n", "controller.beta2", "0 < beta2 < 1", "beta2 =");
    expect_refused(kValid + "alpha2 = 0.9\n", "controller.alpha2", "alpha2 > 1", "alpha2 =");
    expect_refused(kValid + "beta1 = 1.0\n", "controller.beta1", "beta1 > 1", "beta1 =");
  }
  SECTION("unknown law") { expect_refused(with_line("laws", "laws = [\"smc\"]"), "controller.laws", "one of {fprl, dprl, pdprl}", "laws ="); }
  SECTION("continuity residual") {
    expect_refused(with_line("eps2", "eps2 = 5.1"), "controller.eps2", "continuity k + k1 + k2 = eps1 + eps2", "eps2 =");
  }
  SECTION("continuity holds to 1e-9 relative, not beyond") {
    CHECK_NOTHROW(parse_study(with_line("eps2", "eps2 = 5.000000000001"), "x.toml"));
    expect_refused(with_line("eps2", "eps2 = 5.0000001"), "controller.eps2", "continuity", "eps2 =");
  }
  SECTION("continuity binds the PDPRL only") {
    std::string text = with_line("eps2", "eps2 = 7.0");
    const std::string all = "laws = [\"fprl\", \"dprl\", \"pdprl\"]";
    text.replace(text.find(all), all.size(), "laws = [\"fprl\", \"dprl\"]");
    CHECK_NOTHROW(parse_study(text, "x.toml"));
  }
  SECTION("fixed-time condition when asked") {
    expect_refused(kValid + "fixed_time = true\nalpha2 = 1.5\n", "controller.alpha2", "alpha1 + alpha2 = 2", "alpha2 =");
  }
  SECTION("Ts and substeps") {
    expect_refused(kValid + "[simulation]\nTs = 0.0\n", "simulation.Ts", "Ts > 0", "Ts =");
    expect_refused(kValid + "[simulation]\nsubsteps = 0\n", "simulation.substeps", "1 <= substeps <= 1000000000", "substeps =");
    expect_refused(kValid + "[simulation]\nsubsteps = 1.5\n", "simulation.substeps", "expected an integer", "substeps =");
  }
  SECTION("disturbance terms") {
    expect_refused(kValid + "[[disturbance]]\ntype = \"sine\"\nrms = 0.1\n", "disturbance.rms", "unknown key for a sine", "rms =");
    expect_refused(kValid + "[[disturbance]]\ntype = \"chirp\"\n", "disturbance.type", "one of {constant, step, sine, noise}", "type =");
  }
  SECTION("TOML syntax") {
    try {
      parse_study(kValid + "k = = 2\n", "x.toml");
      FAIL("accepted");
    } catch (const StudyError& e) {
      CHECK_THAT(std::string(e.what()), Contains("x.toml:"));
    }
  }
}

TEST_CASE("set overrides (--set) by name (docs/parameters.md), validated like the file", "[study][set]") {
  Study s = parse_study(kValid, "x.toml");
  apply_override(s, "gamma1=1.7");
  CHECK(s.controller.surfaces.gamma1 == 1.7);
  apply_override(s, "Ts=1e-4");
  CHECK(s.simulation.Ts == 1e-4);
  apply_override(s, "zdot=exact");
  CHECK(s.controller.zdot == ZdotMode::exact);
  apply_override(s, "law=dprl");
  CHECK(s.laws == std::vector<LawKind>{LawKind::dprl});
  apply_override(s, "u_max=50");
  CHECK(s.controller.u_max == 50.0);
  const auto refused = [&](const std::string& a, const std::string& key, const std::string& rule) {
    Study copy = s;
    try {
      apply_override(copy, a);
      FAIL("accepted " << a);
    } catch (const StudyError& e) {
      const std::string m = e.what();
      INFO(m);
      CHECK_THAT(m, Contains("--set " + a));
      CHECK_THAT(m, Contains(key));
      CHECK_THAT(m, Contains(rule));
    }
  };
  refused("gamma1=2.5", "gamma1", "1 < gamma1 < 2");
  refused("alpha1=0", "alpha1", "0 < alpha1 < 1");
  refused("nosuch=1", "nosuch", "unknown parameter");
  refused("k=abc", "k", "expected a number");
  refused("observer=magic", "observer", "one of {none, standard, printed}");
  refused("gamma1", "", "expected name=value");
  Study pd = parse_study(kValid, "x.toml");
  Study copy = pd;
  try {
    apply_override(copy, "k=3");
    FAIL("continuity not checked after --set");
  } catch (const StudyError& e) {
    CHECK_THAT(std::string(e.what()), Contains("continuity"));
  }
}

TEST_CASE("a refused run writes nothing and exits non-zero", "[study][cli]") {
  const std::string dir = test::temporary_directory("refused");
  const std::string bad = dir + "/bad.toml";
  test::write_text(bad, with_line("gamma1", "gamma1 = 2.5"));
  const std::string out = dir + "/out";
  const auto run = test::run_cli("simulate '" + bad + "' --out '" + out + "'");
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Contains("bad.toml:"));
  CHECK_THAT(run.err, Contains("gamma1"));
  CHECK(run.out.empty());
  CHECK_FALSE(std::filesystem::exists(out));
  const auto flag = test::run_cli("simulate studies/paper-pendulum.toml --set p=2 --out '" + out + "'");
  CHECK(flag.exit_code == 2);
  CHECK_THAT(flag.err, Contains("0 < p < 1"));
  CHECK_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

TEST_CASE("an initial angle beyond the fall limit is refused", "[study][refusal]") {
  try {
    parse_study(kValid + "[simulation]\nfall_limit = 0.5\n", "x.toml");  // x1(0) = -60 deg = -1.047 rad
    FAIL("accepted");
  } catch (const StudyError& e) {
    CHECK_THAT(std::string(e.what()), Contains("x.toml:4:"));
    CHECK_THAT(std::string(e.what()), Contains("initial.x1_deg"));
    CHECK_THAT(std::string(e.what()), Contains("fall_limit"));
  }
}

TEST_CASE("the study seed drives the noise of its [[disturbance]] terms", "[study][seed]") {
  const std::string text = kValid + "[[disturbance]]\ntype = \"noise\"\nrms = 0.1\n[[disturbance]]\ntype = \"noise\"\nrms = 0.1\nseed = 77\n";
  Study a = parse_study(text, "x.toml");
  Study b = a;
  set_study_seed(b, a.seed + 1);
  CHECK(b.disturbance[0].seed != a.disturbance[0].seed);  // derived: follows the seed
  CHECK(b.disturbance[1].seed == 77);                     // explicit: kept
  Study c = a;
  apply_override(c, "seed=" + std::to_string(a.seed + 1));
  CHECK(c.disturbance[0].seed == b.disturbance[0].seed);
  CHECK(Disturbance(b.disturbance).evaluate(1.3) != Disturbance(a.disturbance).evaluate(1.3));
}
