// The NLopt driver on toy costs with known optima: every offered algorithm reaches its
// tolerance (the global ones from a poor start), NaN never reaches NLopt, an exception
// stops the run and is reported, the equality mode honours its tolerance, an interrupt
// stops after the evaluation in progress, and resuming from a truncated log gives the
// uninterrupted run's answer bit for bit.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <thread>

#include "report/evaluation_log.hpp"
#include "study/study.hpp"
#include "support/cli_runner.hpp"
#include "support/toy_tuning_problem.hpp"
#include "tune/constraint_residuals.hpp"
#include "tune/tuner.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

using test::MemoryCheckpoint;

// Problem: the toy study with `tune_table` appended.
test::ToyProblem problem(const std::string& tune_table) { return test::toy_problem(tune_table); }

const std::string& kSpace = test::kToySpace;

// A smooth bowl, minimum 0 at the optimum, scaled so a unit-box step of 0.01 costs ~1e-4.
double bowl(const ControllerSpec& c) {
  const double a = (c.surfaces.lambda1 - 3.0) / 9.5;
  const double b = (c.surfaces.gamma1 - 1.6) / 0.9;
  const double d = std::log(c.gains.k / 5.0) / std::log(1000.0);
  return a * a + b * b + d * d;
}

// The bowl plus ripples: local minima every 1/4 of the box that trap a local search,
// the global one still at the optimum.
double rippled(const ControllerSpec& c) {
  const double a = (c.surfaces.lambda1 - 3.0) / 9.5;
  const double b = (c.surfaces.gamma1 - 1.6) / 0.9;
  const double d = std::log(c.gains.k / 5.0) / std::log(1000.0);
  double f = 0;
  for (double u : {a, b, d}) f += u * u + 0.02 * (1.0 - std::cos(2.0 * std::numbers::pi * 4.0 * u));
  return f;
}

TuningCost toy_cost(double (*f)(const ControllerSpec&), int* calls = nullptr) {
  TuningCost cost;
  cost.objective_names = {"value", "lambda1"};
  cost.evaluate = [f, calls](const ControllerSpec& c) {
    if (calls) ++*calls;
    return CostSample{f(c), {f(c), c.surfaces.lambda1}};
  };
  return cost;
}

std::string stage(const std::string& algorithm, long evaluations, const std::string& extra = "") {
  return "[[tune.stage]]\nalgorithm = \"" + algorithm + "\"\nmax_evaluations = " + std::to_string(evaluations) + "\n" +
         extra;
}

}  // namespace

TEST_CASE("every algorithm reaches the known optimum of a toy cost", "[tune][tuner]") {
  struct Case {
    std::string algorithm;
    std::string extra;
    long evaluations;
    bool rippled;     // global ones face the rippled bowl from a poor start
    double tolerance; // on the cost (optimum 0)
  };
  const std::vector<Case> cases = {
      {"LN_BOBYQA", "", 400, false, 1e-8},
      {"LN_COBYLA", "", 600, false, 1e-6},
      {"LN_NELDERMEAD", "", 800, false, 1e-6},
      {"LN_SBPLX", "", 800, false, 1e-6},
      {"AUGLAG", "local = \"LN_BOBYQA\"\n", 800, false, 1e-6},
      {"AUGLAG_EQ", "local = \"LN_BOBYQA\"\n", 800, false, 1e-6},
      {"GN_DIRECT_L", "", 1500, true, 1e-4},
      {"GN_CRS2_LM", "", 2000, true, 1e-4},
      {"GN_ISRES", "", 6000, true, 1e-3},
      {"GN_ESCH", "", 8000, true, 1e-3},
      {"GN_MLSL_LDS", "local = \"LN_BOBYQA\"\nlocal_max_evaluations = 200\n", 3000, true, 1e-6},
  };
  for (const Case& c : cases) {
    DYNAMIC_SECTION(c.algorithm) {
      const test::ToyProblem p = problem("[tune]\n" + kSpace + stage(c.algorithm, c.evaluations, c.extra));
      const TuningCost cost = toy_cost(c.rippled ? rippled : bowl);
      TuneRunOptions options;
      options.seed = 3;
      const TuneSummary s = run_tuner(p.space, cost, p.settings, options);
      INFO(c.algorithm << ": " << s.history.size() << " evaluations, best " << s.best_cost << ", " << s.termination.text());
      CHECK(s.best_cost <= c.tolerance);
      CHECK(static_cast<long>(s.history.size()) <= c.evaluations);
      const ControllerSpec best = p.space.controller(s.best_decision);
      CHECK(best.surfaces.lambda1 == Approx(3.0).margin(c.rippled ? 0.4 : 0.05));
      if (c.rippled) CHECK(rippled(p.space.controller(s.start_decision)) > 0.1);  // a poor start
    }
  }
}

TEST_CASE("a local search polishes a global one (two-stage pipeline)", "[tune][tuner]") {
  const test::ToyProblem p = problem("[tune]\n" + kSpace + stage("GN_DIRECT_L", 300) + stage("LN_BOBYQA", 300));
  TuneRunOptions options;
  const TuneSummary s = run_tuner(p.space, toy_cost(bowl), p.settings, options);
  REQUIRE(s.stages.size() == 2);
  CHECK(s.stages[0].evaluations <= 300);
  CHECK(s.stages[1].first_evaluation == s.stages[0].evaluations);
  CHECK(s.stages[1].best_cost <= s.stages[0].best_cost);
  CHECK(s.best_cost < 1e-9);
  // The polish starts from the global stage's best point.
  CHECK(s.history[static_cast<std::size_t>(s.stages[1].first_evaluation)].cost == s.stages[0].best_cost);
}

TEST_CASE("NaN and inf costs never reach NLopt and the best cost is finite", "[tune][tuner]") {
  const test::ToyProblem p = problem("[tune]\nnonfinite_cost = 1e6\n" + kSpace + stage("GN_CRS2_LM", 300) + stage("LN_SBPLX", 200));
  TuningCost cost;
  cost.objective_names = {"value"};
  // NaN for lambda1 > 5 (half the box), inf for k < 0.5.
  cost.evaluate = [](const ControllerSpec& c) {
    if (c.surfaces.lambda1 > 5.0) return CostSample{std::nan(""), {std::nan("")}};
    if (c.gains.k < 0.5) return CostSample{INFINITY, {INFINITY}};
    return CostSample{bowl(c), {bowl(c)}};
  };
  const TuneSummary s = run_tuner(p.space, cost, p.settings, TuneRunOptions{});
  bool saw_nonfinite = false;
  for (const auto& r : s.history) {
    REQUIRE(std::isfinite(r.cost));
    if (r.cost == 1e6) saw_nonfinite = true;
  }
  CHECK(saw_nonfinite);
  CHECK(std::isfinite(s.best_cost));
  CHECK(s.best_cost < 1e-3);
}

TEST_CASE("an exception inside an evaluation stops the run and is reported", "[tune][tuner]") {
  const test::ToyProblem p = problem("[tune]\n" + kSpace + stage("LN_BOBYQA", 500) + stage("LN_SBPLX", 500));
  int calls = 0;
  TuningCost cost;
  cost.objective_names = {};
  cost.evaluate = [&calls](const ControllerSpec& c) -> CostSample {
    if (++calls == 7) throw std::runtime_error("simulator exploded");
    return CostSample{bowl(c), {}};
  };
  try {
    run_tuner(p.space, cost, p.settings, TuneRunOptions{});
    FAIL("no exception");
  } catch (const TuneEvaluationError& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Contains("simulator exploded"));
    CHECK_THAT(m, Contains("evaluation 6"));
    CHECK_THAT(m, Contains("LN_BOBYQA"));
    CHECK_THAT(m, Contains("lambda1 = "));
    CHECK_THAT(m, Contains("force_stop"));
  }
  CHECK(calls == 7);  // nothing evaluated after the throw, the second stage never ran
}

TEST_CASE("equality mode keeps the continuity residual within its tolerance", "[tune][tuner]") {
  for (const std::string algorithm : {"LN_COBYLA", "AUGLAG"}) {
    DYNAMIC_SECTION(algorithm) {
      const test::ToyProblem p = problem(R"([tune]
constraint = "equality"
equality_tolerance = 1e-6
[tune.free]
k = { lower = 0.5, upper = 20.0 }
eps1 = { lower = 0.5, upper = 20.0 }
eps2 = { lower = 0.5, upper = 20.0 }
)" + stage(algorithm, 3000, algorithm == "AUGLAG" ? "local = \"LN_BOBYQA\"\nxtol_rel = 1e-10\n" : "xtol_rel = 1e-10\n"));
      // Wants eps1 = 12, eps2 = 3 and k small; the constraint k + 8 = eps1 + eps2 binds.
      TuningCost cost;
      cost.evaluate = [](const ControllerSpec& c) {
        const double a = c.gains.eps1 - 12.0, b = c.gains.eps2 - 3.0;
        return CostSample{a * a + b * b + 0.1 * c.gains.k, {}};
      };
      const TuneSummary s = run_tuner(p.space, cost, p.settings, TuneRunOptions{});
      const ControllerSpec best = p.space.controller(s.best_decision);
      INFO(algorithm << " k " << best.gains.k << " eps1 " << best.gains.eps1 << " eps2 " << best.gains.eps2);
      // The best point overall may be infeasible; the last evaluations are feasible.
      const ControllerSpec last = p.space.controller(s.history.back().decision);
      CHECK(std::abs(continuity_residual(last.gains)) <= 1e-4);
      // Analytic optimum: eps1 = 12 - d/2, eps2 = 3 - d/2, k = 7 - d minimising d^2/2 + 0.1 (7 - d): d = 0.1.
      CHECK(last.gains.k == Approx(6.9).margin(0.01));
      CHECK(last.gains.eps1 == Approx(11.95).margin(0.01));
    }
  }
}

TEST_CASE("resume from a truncated log replays it and ends with the same bits", "[tune][tuner][resume]") {
  const test::ToyProblem p = problem("[tune]\n" + kSpace + stage("GN_CRS2_LM", 150) + stage("LN_NELDERMEAD", 100));
  const std::string dir = test::temporary_directory("tuner-resume");
  const std::string full_path = dir + "/full.log", cut_path = dir + "/cut.log";
  int calls = 0;
  const TuningCost cost = toy_cost(rippled, &calls);
  TuneSummary full;
  {
    EvaluationLog log(full_path, 77, p.space.dimension(), cost.objective_names, false);
    TuneRunOptions o;
    o.seed = 11;
    o.log = &log;
    full = run_tuner(p.space, cost, p.settings, o);
  }
  REQUIRE(calls == static_cast<int>(full.history.size()));
  // Cut after 97 complete records and half a line (a kill in the middle of a write).
  std::ifstream in(full_path);
  std::string text, line;
  int lines = 0;
  while (std::getline(in, line)) {
    if (line[0] == '#' || lines < 97) text += line + "\n";
    else if (lines == 97) text += line.substr(0, line.size() / 2);
    if (line[0] != '#') ++lines;
  }
  test::write_text(cut_path, text);
  calls = 0;
  TuneSummary resumed;
  {
    EvaluationLog log(cut_path, 77, p.space.dimension(), cost.objective_names, true);
    REQUIRE(log.replay().size() == 97);
    TuneRunOptions o;
    o.seed = 11;
    o.log = &log;
    resumed = run_tuner(p.space, cost, p.settings, o);
  }
  CHECK(resumed.replayed == 97);
  CHECK(calls == static_cast<int>(full.history.size()) - 97);
  CHECK(resumed.best_index == full.best_index);
  CHECK(std::bit_cast<std::uint64_t>(resumed.best_cost) == std::bit_cast<std::uint64_t>(full.best_cost));
  CHECK(resumed.best_decision == full.best_decision);
  std::ifstream a(full_path), b(cut_path);
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  CHECK(sa.str() == sb.str());  // the resumed log is the uninterrupted one, byte for byte

  // A different fingerprint is refused.
  CHECK_THROWS_WITH(EvaluationLog(cut_path, 78, p.space.dimension(), cost.objective_names, true),
                    Contains("different study"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("an interrupt stops the run after the evaluation in progress", "[tune][tuner]") {
  const test::ToyProblem p = problem("[tune]\n" + kSpace + stage("GN_CRS2_LM", 500) + stage("LN_BOBYQA", 100));
  std::atomic<bool> interrupt{false};
  int calls = 0;
  TuningCost cost;
  cost.evaluate = [&](const ControllerSpec& c) {
    if (++calls == 40) interrupt = true;  // "SIGINT" arrives during evaluation 39
    return CostSample{bowl(c), {}};
  };
  TuneRunOptions o;
  o.interrupt = &interrupt;
  const TuneSummary s = run_tuner(p.space, cost, p.settings, o);
  CHECK(s.interrupted);
  CHECK(s.termination.reason == TuneTermination::interrupted);
  CHECK(s.history.size() == 40);
  CHECK(calls == 40);
  CHECK(s.stages[1].termination.reason == TuneTermination::not_run);
  CHECK(std::isfinite(s.best_cost));
}

TEST_CASE("the same seed gives the same path, another seed another one", "[tune][tuner]") {
  const test::ToyProblem p = problem("[tune]\n" + kSpace + stage("GN_CRS2_LM", 120));
  TuneRunOptions o;
  o.seed = 5;
  const TuneSummary a = run_tuner(p.space, toy_cost(rippled), p.settings, o);
  const TuneSummary b = run_tuner(p.space, toy_cost(rippled), p.settings, o);
  o.seed = 6;
  const TuneSummary c = run_tuner(p.space, toy_cost(rippled), p.settings, o);
  REQUIRE(a.history.size() == b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) REQUIRE(a.history[i].decision == b.history[i].decision);
  bool differs = c.history.size() != a.history.size();
  for (std::size_t i = 0; !differs && i < a.history.size(); ++i) differs = a.history[i].decision != c.history[i].decision;
  CHECK(differs);
}

TEST_CASE("budgets: evaluations, time and tolerance each stop a stage and say so", "[tune][tuner]") {
  SECTION("time budget of the run") {
    const test::ToyProblem p = problem("[tune]\nmax_time = 0.3\n" + kSpace + stage("GN_CRS2_LM", 100000));
    TuningCost cost;
    cost.evaluate = [](const ControllerSpec& c) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      return CostSample{bowl(c), {}};
    };
    const auto t0 = std::chrono::steady_clock::now();
    const TuneSummary s = run_tuner(p.space, cost, p.settings, TuneRunOptions{});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(s.termination.reason == TuneTermination::time_budget);
    CHECK(seconds < 1.5);
    CHECK(s.history.size() < 100);
  }
  SECTION("tolerance") {
    const test::ToyProblem p = problem("[tune]\n" + kSpace + stage("LN_NELDERMEAD", 100000, "ftol_rel = 1e-9\n"));
    TuningCost cost;  // minimum 1, so a relative tolerance is meaningful
    cost.evaluate = [](const ControllerSpec& c) { return CostSample{1.0 + bowl(c), {}}; };
    const TuneSummary s = run_tuner(p.space, cost, p.settings, TuneRunOptions{});
    CHECK(s.best_cost < 1.0 + 1e-5);
    CHECK(s.termination.reason == TuneTermination::ftol_reached);
    CHECK(s.history.size() < 1000);
  }
  SECTION("evaluations") {
    const test::ToyProblem p = problem("[tune]\n" + kSpace + stage("LN_SBPLX", 37));
    const TuneSummary s = run_tuner(p.space, toy_cost(rippled), p.settings, TuneRunOptions{});
    CHECK(s.termination.reason == TuneTermination::evaluation_budget);
    CHECK(s.history.size() == 37);
  }
}


TEST_CASE("pagmo stages (cmaes, xnes, sade, pso) reach the toy optimum, spend their cap exactly, repeat and replay",
          "[tune][tuner][pagmo]") {
  struct Case {
    std::string algorithm;
    long evaluations;
    bool rippled;
    double tolerance;
  };
  const std::vector<Case> cases = {
      {"cmaes", 600, false, 1e-8},
      {"xnes", 900, false, 1e-6},
      {"sade", 2000, true, 1e-3},
      {"pso", 2000, true, 1e-3},
  };
  for (const Case& c : cases) {
    DYNAMIC_SECTION(c.algorithm) {
      const test::ToyProblem p = problem("[tune]\n" + kSpace + stage(c.algorithm, c.evaluations, "initial_step = 0.3\n"));
      const TuningCost cost = toy_cost(c.rippled ? rippled : bowl);
      TuneRunOptions options;
      options.seed = 5;
      MemoryCheckpoint log;
      options.log = &log;
      const TuneSummary s = run_tuner(p.space, cost, p.settings, options);
      INFO(c.algorithm << ": " << s.history.size() << " evaluations, best " << s.best_cost << ", " << s.termination.text());
      CHECK(s.best_cost <= c.tolerance);
      CHECK(static_cast<long>(s.history.size()) == c.evaluations);
      CHECK(s.history.front().decision == s.start_decision);  // the population holds the start point
      for (const auto& r : s.history)
        for (double y : r.decision) CHECK((y >= 0.0 && y <= 1.0));
      // Same seed: the same path; replaying the first half of the log: the same answer.
      const TuneSummary again = run_tuner(p.space, cost, p.settings, options);
      CHECK(again.best_decision == s.best_decision);
      MemoryCheckpoint half;
      half.to_replay.assign(log.records.begin(), log.records.begin() + c.evaluations / 2);
      int calls = 0;
      TuneRunOptions resumed = options;
      resumed.log = &half;
      const TuneSummary r = run_tuner(p.space, toy_cost(c.rippled ? rippled : bowl, &calls), p.settings, resumed);
      CHECK(r.replayed == c.evaluations / 2);
      CHECK(calls == c.evaluations - c.evaluations / 2);
      CHECK(r.best_decision == s.best_decision);
      CHECK(r.best_cost == s.best_cost);
    }
  }
}
