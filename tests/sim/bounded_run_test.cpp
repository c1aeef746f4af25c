// Bounded runs (docs/study-inheritance.md): inf and nan are refused wherever a real is
// read, a simulation longer than max_rk4_steps RK4 steps (horizon / Ts * substeps, per
// scenario) is refused with the rule in the message, exit code 2, nothing written; and
// SimulationOptions::sample_count() never converts a non-finite ratio to an integer.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/simulation_types.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"
#include "support/cli_runner.hpp"
#include "support/study_text.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

const std::string kPaper = std::string(SMCTUNE_SOURCE_DIR) + "/studies/paper-pendulum.toml";
const std::string kRobust = std::string(SMCTUNE_SOURCE_DIR) + "/studies/robust-pendulum.toml";

// A study over the paper's, with `text` merged on top (the file x.toml in `dir`).
std::string derived_study(const std::string& dir, const std::string& text, const std::string& base = kPaper) {
  const std::string path = dir + "/x.toml";
  test::write_text(path, "[study]\nextends = \"" + base + "\"\nname = \"x\"\n" + text);
  return path;
}

std::string load_refusal(const std::string& path) {
  try {
    load_study(path);
  } catch (const StudyError& e) {
    return e.what();
  }
  FAIL("accepted " << path);
  return {};
}

}  // namespace

TEST_CASE("sample_count is exact for valid settings and throws for the rest", "[sim][bounded]") {
  SimulationOptions o;
  o.Ts = 1e-3;
  o.horizon = 10.0;
  o.substeps = 4;
  CHECK(o.sample_count() == 10000);
  CHECK(o.rk4_steps() == Approx(40000.0));
  o.horizon = 0.0;
  CHECK(o.sample_count() == 0);
  for (const double horizon : {std::numeric_limits<double>::infinity(), std::nan(""), -1.0, 1e7}) {
    CAPTURE(horizon);
    o.horizon = horizon;
    CHECK_THROWS_AS(o.sample_count(), std::invalid_argument);
  }
  o.horizon = 10.0;
  o.Ts = 0.0;  // 10 / 0 = inf
  CHECK_THROWS_AS(o.sample_count(), std::invalid_argument);
  o.Ts = 1e-300;
  o.substeps = std::numeric_limits<int>::max();
  CHECK(std::isinf(o.rk4_steps()));  // a double: no integer overflow
}

TEST_CASE("non-finite reals are refused in study files", "[study][bounded][refusal]") {
  const std::string dir = test::temporary_directory("bounded-file");
  const struct {
    std::string text, key, needle;
  } cases[] = {
      {"[simulation]\nTs = inf\n", "simulation.Ts", "Ts = inf"},
      {"[simulation]\nhorizon = nan\n", "simulation.horizon", "horizon = nan"},
      {"[controller]\nk = -inf\n", "controller.k", "k = -inf"},
      {"[plant]\nL = +inf\n", "plant.L", "L = +inf"},
      {"[[disturbance]]\ntype = \"sine\"\namplitude = inf\n", "disturbance.amplitude", "amplitude = inf"},
      {"[objective.metrics]\nsteady_window = inf\n", "objective.metrics.steady_window", "steady_window = inf"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    const std::string path = derived_study(dir, c.text);
    const std::string m = load_refusal(path);
    INFO(m);
    const std::string full = "[study]\nextends = \"" + kPaper + "\"\nname = \"x\"\n" + c.text;
    CHECK_THAT(m, Contains(path + ":" + std::to_string(test::line_of(full, c.needle)) + ":"));
    CHECK_THAT(m, Contains("'" + c.key + "'"));
    CHECK_THAT(m, Contains("finite"));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("runs longer than 1e9 RK4 steps are refused with the rule", "[study][bounded][refusal]") {
  const std::string dir = test::temporary_directory("bounded-steps");
  SECTION("Ts = 1e-12") {
    const std::string m = load_refusal(derived_study(dir, "[simulation]\nTs = 1e-12\n"));
    CHECK_THAT(m, Contains("x.toml:5:"));
    CHECK_THAT(m, Contains("'simulation.Ts'"));
    CHECK_THAT(m, Contains("horizon / Ts * substeps <= 1e9"));
    CHECK_THAT(m, Contains("10 / 1e-12 * 1 = 1e+13"));
  }
  SECTION("horizon = 1e9") {
    const std::string m = load_refusal(derived_study(dir, "[simulation]\nhorizon = 1e9\n"));
    CHECK_THAT(m, Contains("x.toml:5:"));
    CHECK_THAT(m, Contains("'simulation.horizon'"));
    CHECK_THAT(m, Contains("horizon / Ts * substeps <= 1e9"));
  }
  SECTION("substeps = 100000000") {
    const std::string m = load_refusal(derived_study(dir, "[simulation]\nsubsteps = 100000000\n"));
    CHECK_THAT(m, Contains("'simulation.substeps'"));
    CHECK_THAT(m, Contains("= 1e+12"));
  }
  SECTION("exactly 1e9 steps is still a run") {
    const Study s = load_study(derived_study(dir, "[simulation]\nhorizon = 1000.0\nsubsteps = 1000\n"));
    CHECK(s.simulation.rk4_steps() == max_rk4_steps);
  }
  SECTION("a scenario set's Ts values are checked one by one") {
    const std::string text = "[[scenarios.sets.fine]]\nTs = [1e-3, 1e-9]\n";
    const std::string m = load_refusal(derived_study(dir, text, kRobust));
    INFO(m);
    CHECK_THAT(m, Contains("x.toml:5:"));
    CHECK_THAT(m, Contains("'scenarios.sets.fine.Ts'"));
    CHECK_THAT(m, Contains("scenario 1 of set 'fine'"));
    CHECK_THAT(m, Contains("10 / 1e-09 * 1 = 1e+10"));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("bounded runs through the CLI: exit 2, the --set named, nothing written", "[cli][bounded][refusal]") {
  const std::string dir = test::temporary_directory("bounded-cli");
  const std::string out = dir + "/out";
  const struct {
    std::string flags, rule;
  } cases[] = {
      {"--set horizon=inf", "a finite number"},
      {"--set horizon=+inf", "a finite number"},
      {"--set Ts=nan", "a finite number"},
      {"--set k=inf", "a finite number"},
      {"--set Ts=1e-12", "horizon / Ts * substeps <= 1e9"},
      {"--set horizon=1e9", "horizon / Ts * substeps <= 1e9"},
      {"--set substeps=100000000", "horizon / Ts * substeps <= 1e9"},
      {"--set substeps=1e8", "expected an integer"},
      {"--set Ts=1e-7 --set substeps=100", "horizon / Ts * substeps <= 1e9"},
  };
  for (const auto& c : cases) {
    const auto run = test::run_cli("simulate studies/paper-pendulum.toml " + c.flags + " --out '" + out + "'");
    CAPTURE(c.flags, run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Contains(c.rule));
    CHECK_THAT(run.err, Contains(c.flags.substr(0, c.flags.find(' ', 6))));  // the (first) --set
    CHECK(run.out.empty());
    CHECK_FALSE(std::filesystem::exists(out));
  }
  // A scenario set's Ts with the study's horizon: evaluate refuses before it writes.
  const std::string fine = derived_study(dir, "[[scenarios.sets.fine]]\nTs = [1e-9]\n", kRobust);
  const auto evaluate = test::run_cli("evaluate '" + fine + "' --scenarios fine --out '" + out + "'");
  CHECK(evaluate.exit_code == 2);
  CHECK_THAT(evaluate.err, Contains("scenarios.sets.fine.Ts"));
  CHECK_FALSE(std::filesystem::exists(out));
  // --set horizon makes a set's finest Ts too fine (2e4 / 1e-5 = 2e9 steps), though the
  // study's own Ts = 1e-3 gives 2e7: the --set is named.
  const std::string finer = derived_study(dir, "[[scenarios.sets.fine]]\nTs = [1e-3, 1e-5]\n", kRobust);
  REQUIRE_NOTHROW(load_study(finer));
  const auto horizon = test::run_cli("evaluate '" + finer + "' --scenarios fine --set horizon=2e4 --out '" + out + "'");
  CHECK(horizon.exit_code == 2);
  CHECK_THAT(horizon.err, Contains("--set horizon=2e4"));
  CHECK_THAT(horizon.err, Contains("scenario 1 of set 'fine'"));
  CHECK_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}
