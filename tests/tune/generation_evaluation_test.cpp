// Whole generations evaluated together (tune/generation_replay.hpp): the pagmo stages
// handed a cost with evaluate_many take exactly the path of the one-point-at-a-time run
// (every record's point, cost and objectives bit for bit), ask for whole generations,
// waste no evaluation where the algorithm draws its generations whole, report an
// evaluation's exception at its sequential index, and resume from a truncated log.
#include <catch2/catch.hpp>

#include <atomic>
#include <bit>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "support/toy_tuning_problem.hpp"
#include "tune/generation_replay.hpp"
#include "tune/tuner.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

using test::MemoryCheckpoint;

test::ToyProblem problem(const std::string& algorithm, long evaluations, int population = 0) {
  std::string text = "[tune]\n" + test::kToySpace + "[[tune.stage]]\nalgorithm = \"" + algorithm +
                     "\"\nmax_evaluations = " + std::to_string(evaluations) + "\ninitial_step = 0.3\n";
  if (population > 0) text += "population = " + std::to_string(population) + "\n";
  return test::toy_problem(text);
}

// A rippled bowl (local minima every 1/4 of the box), minimum 0 at lambda1 = 3,
// gamma1 = 1.6, k = 5; one requirement (lambda1 <= 4) so feasibility ranks too.
CostSample rippled(const ControllerSpec& c) {
  const double a = (c.surfaces.lambda1 - 3.0) / 9.5;
  const double b = (c.surfaces.gamma1 - 1.6) / 0.9;
  const double d = std::log(c.gains.k / 5.0) / std::log(1000.0);
  double f = 0;
  for (double u : {a, b, d}) f += u * u + 0.02 * (1.0 - std::cos(2.0 * std::numbers::pi * 4.0 * u));
  return CostSample{f, {f, c.surfaces.lambda1}, {c.surfaces.lambda1 / 4.0 - 1.0}};
}

// evaluate_many over TBB tasks, outcome i in slot i (what the study's cost does through
// Evaluator::evaluate_many).
std::function<std::vector<CostOutcome>(const std::vector<ControllerSpec>&)> in_parallel(
    std::function<CostSample(const ControllerSpec&)> evaluate) {
  return [evaluate](const std::vector<ControllerSpec>& controllers) {
    std::vector<CostOutcome> out(controllers.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, controllers.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        try {
          out[i].sample = evaluate(controllers[i]);
        } catch (...) {
          out[i].error = std::current_exception();
        }
      }
    });
    return out;
  };
}

struct CountingCost {
  TuningCost cost;
  int single = 0;                       // evaluate() calls made by the tuner itself
  std::vector<std::size_t> batches;     // sizes handed to evaluate_many
};

// `batched`: evaluate_many evaluates in a plain loop, recording the batch sizes.
void make_cost(CountingCost& c, bool batched) {
  c.cost.objective_names = {"value", "lambda1"};
  c.cost.constraint_names = {"lambda1_max"};
  c.cost.evaluate = [&c](const ControllerSpec& s) {
    ++c.single;
    return rippled(s);
  };
  if (batched)
    c.cost.evaluate_many = [&c](const std::vector<ControllerSpec>& controllers) {
      c.batches.push_back(controllers.size());
      std::vector<CostOutcome> out(controllers.size());
      for (std::size_t i = 0; i < controllers.size(); ++i) out[i].sample = rippled(controllers[i]);
      return out;
    };
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void check_same_history(const TuneSummary& a, const TuneSummary& b) {
  REQUIRE(a.history.size() == b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    const EvaluationRecord &x = a.history[i], &y = b.history[i];
    INFO("evaluation " << i);
    REQUIRE(x.decision.size() == y.decision.size());
    for (std::size_t d = 0; d < x.decision.size(); ++d) CHECK(same_bits(x.decision[d], y.decision[d]));
    CHECK(same_bits(x.cost, y.cost));
    REQUIRE(x.objectives.size() == y.objectives.size());
    for (std::size_t k = 0; k < x.objectives.size(); ++k) CHECK(same_bits(x.objectives[k], y.objectives[k]));
  }
  CHECK(a.best_index == b.best_index);
  CHECK(a.termination.text() == b.termination.text());
}


}  // namespace

TEST_CASE("pagmo stages evaluate whole generations on the one-at-a-time path, bit for bit", "[tune][generation]") {
  struct Case {
    std::string algorithm;
    long evaluations;
    int population;    // 0: the stage's default (4 + 3 ln 3 = 7 for cmaes, xnes; 20 for sade, pso)
    bool generational;  // every generation drawn whole
  };
  const std::vector<Case> cases = {
      {"cmaes", 300, 0, true}, {"cmaes", 301, 12, true}, {"xnes", 250, 0, true},
      {"sade", 400, 0, true},  {"pso", 200, 0, false},
  };
  for (const Case& c : cases) {
    DYNAMIC_SECTION(c.algorithm << " " << c.evaluations << " population " << c.population) {
      const test::ToyProblem p = problem(c.algorithm, c.evaluations, c.population);
      TuneRunOptions options;
      options.seed = 3;
      CountingCost one, many;
      make_cost(one, false);
      make_cost(many, true);
      const TuneSummary a = run_tuner(p.space, one.cost, p.settings, options);
      const TuneSummary b = run_tuner(p.space, many.cost, p.settings, options);
      check_same_history(a, b);
      CHECK(static_cast<long>(b.history.size()) == c.evaluations);
      CHECK(one.single == c.evaluations);
      REQUIRE_FALSE(many.batches.empty());
      const std::size_t P = c.population > 0 ? static_cast<std::size_t>(c.population) : c.algorithm == "cmaes" || c.algorithm == "xnes" ? 7u : 20u;
      CHECK(many.batches.front() == P);  // the first population at once
      std::size_t batched = 0;
      for (std::size_t s : many.batches) batched += s;
      if (c.generational) {
        // Every generation at once (the last cut by the cap; a last single point is
        // evaluated on its own), and every point gathered was one the run went on to ask
        // for: no evaluation wasted.
        for (std::size_t i = 0; i + 1 < many.batches.size(); ++i) CHECK(many.batches[i] == P);
        CHECK(many.batches.back() <= P);
        CHECK(many.single == (c.evaluations % static_cast<long>(P) == 1 ? 1 : 0));
        CHECK(static_cast<long>(batched) + many.single == c.evaluations);
      } else {
        // pso: its first population at once, then one particle at a time.
        CHECK(many.batches.size() == 1);
        CHECK(static_cast<long>(batched) + many.single == c.evaluations);
      }
    }
  }
}

TEST_CASE("a generation evaluated over threads gives the same path at any thread count", "[tune][generation]") {
  const test::ToyProblem p = problem("cmaes", 200);
  TuneRunOptions options;
  options.seed = 11;
  CountingCost one;
  make_cost(one, false);
  const TuneSummary a = run_tuner(p.space, one.cost, p.settings, options);
  for (int threads : {1, 2, 3}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    TuningCost cost = one.cost;
    cost.evaluate = rippled;
    cost.evaluate_many = in_parallel(rippled);
    INFO(threads << " threads");
    check_same_history(a, run_tuner(p.space, cost, p.settings, options));
  }
}

TEST_CASE("an evaluate_many that throws falls back to one point at a time, on the same path", "[tune][generation]") {
  const test::ToyProblem p = problem("xnes", 120);
  CountingCost one, failing;
  make_cost(one, false);
  make_cost(failing, true);
  failing.cost.evaluate_many = [&failing](const std::vector<ControllerSpec>& cs) -> std::vector<CostOutcome> {
    failing.batches.push_back(cs.size());
    throw std::runtime_error("the pool is down");
  };
  const TuneSummary a = run_tuner(p.space, one.cost, p.settings, TuneRunOptions{});
  const TuneSummary b = run_tuner(p.space, failing.cost, p.settings, TuneRunOptions{});
  check_same_history(a, b);
  CHECK(failing.single == 120);  // every point evaluated alone, once
  CHECK_FALSE(failing.batches.empty());
}

TEST_CASE("an evaluation that throws inside a generation is reported at its place in the sequence", "[tune][generation]") {
  const test::ToyProblem p = problem("cmaes", 300);
  // Throws at the 40th point the sequential run asks for (inside the sixth generation of
  // 7), whichever order the points are evaluated in.
  CountingCost probe;
  make_cost(probe, false);
  const TuneSummary full = run_tuner(p.space, probe.cost, p.settings, TuneRunOptions{});
  const std::vector<double> bad = full.history[39].decision;
  const auto explodes = [&p, bad](const ControllerSpec& c) {
    if (c.surfaces.lambda1 == p.space.controller(bad).surfaces.lambda1) throw std::runtime_error("simulator exploded");
    return rippled(c);
  };
  std::string messages[2];
  for (int batched = 0; batched < 2; ++batched) {
    TuningCost cost = probe.cost;
    cost.evaluate = explodes;
    if (batched) cost.evaluate_many = in_parallel(explodes);
    try {
      run_tuner(p.space, cost, p.settings, TuneRunOptions{});
      FAIL("no exception");
    } catch (const TuneEvaluationError& e) {
      messages[batched] = e.what();
    }
  }
  CHECK_THAT(messages[1], Contains("evaluation 39 ") && Contains("simulator exploded"));
  CHECK(messages[0] == messages[1]);
}

TEST_CASE("a run resumed from a truncated log ends with the uninterrupted run's bits", "[tune][generation][resume]") {
  const test::ToyProblem p = problem("sade", 300);
  TuneRunOptions options;
  options.seed = 4;
  MemoryCheckpoint log;
  options.log = &log;
  CountingCost first;
  make_cost(first, true);
  const TuneSummary a = run_tuner(p.space, first.cost, p.settings, options);
  // Cut inside a generation (20 points each): 137 = 6 generations and 17 points.
  MemoryCheckpoint half;
  half.to_replay.assign(log.records.begin(), log.records.begin() + 137);
  options.log = &half;
  CountingCost resumed;
  make_cost(resumed, true);
  const TuneSummary b = run_tuner(p.space, resumed.cost, p.settings, options);
  check_same_history(a, b);
  CHECK(b.replayed == 137);
  std::size_t batched = 0;
  for (std::size_t s : resumed.batches) batched += s;
  CHECK(batched + static_cast<std::size_t>(resumed.single) == 300 - 137);  // nothing evaluated twice
  CHECK(resumed.batches.front() == 3);  // the rest of the cut generation, then whole ones
}

TEST_CASE("GenerationReplay commits in call order and refuses a procedure that is not deterministic", "[tune][generation]") {
  // A toy algorithm: generation g has 4 points; point i of it is the previous generation's
  // best answer plus i. Answers: f(y) = (y - 10)^2.
  std::vector<double> committed;
  std::vector<std::size_t> batches;
  int evaluations = 0;
  GenerationReplay replay(
      1,
      [&](const pagmo::vector_double& y) {
        committed.push_back(y[0]);
        return pagmo::vector_double{(y[0] - 10.0) * (y[0] - 10.0)};
      },
      [&](const std::vector<pagmo::vector_double>& points) {
        batches.push_back(points.size());
        evaluations += static_cast<int>(points.size());
      },
      [](std::size_t k) { return 4 - k % 4; });
  std::vector<double> sequence;
  const auto procedure = [&](int shift) {
    sequence.clear();
    double best = 0.0;
    for (int g = 0; g < 5; ++g) {
      double best_f = 1e300, next = best;
      for (int i = 0; i < 4; ++i) {
        const double y = best + i + shift;
        sequence.push_back(y);
        const double f = replay.fitness({y})[0];
        if (f < best_f) best_f = f, next = y;
      }
      best = next;
    }
  };
  replay.run([&] { procedure(0); });
  CHECK(committed == sequence);  // each point once, in the algorithm's order
  CHECK(sequence.back() == 13.0);  // bests 0 -> 3 -> 6 -> 9 -> 10 (+ 0..3): the run with true answers
  // Each distinct point evaluated once: a generation's first point is the previous best,
  // already evaluated, so the later batches hold 3; the last generation's 10, 11, 12 are
  // ready and its 13 (one point left in the generation) is committed alone.
  CHECK(batches == std::vector<std::size_t>{4, 3, 3, 3});
  CHECK(evaluations == 13);
  CHECK(replay.unused_prefetches() == 0);
  CHECK_THROWS_AS(replay.run([&] { procedure(1); }), std::logic_error);
}

TEST_CASE("GenerationReplay evaluates a point asked for twice once", "[tune][generation]") {
  std::vector<double> committed;
  std::vector<std::vector<double>> prefetched;
  GenerationReplay replay(
      1,
      [&](const pagmo::vector_double& y) {
        committed.push_back(y[0]);
        return pagmo::vector_double{y[0]};
      },
      [&](const std::vector<pagmo::vector_double>& points) {
        for (const auto& y : points) prefetched.push_back(y);
      },
      [](std::size_t k) { return 4 - k % 4; });
  // Two generations of 4, each with a repeated point (a point clamped to the box, a
  // parent copied whole).
  replay.run([&] {
    for (double y : {0.5, 1.0, 1.0, 0.25, 1.0, 0.75, 0.75, 1.0}) replay.fitness({y});
  });
  CHECK(committed == std::vector<double>{0.5, 1.0, 1.0, 0.25, 1.0, 0.75, 0.75, 1.0});
  REQUIRE(prefetched.size() == 4);  // 0.5, 1, 0.25; then 0.75 (1 was ready)
  CHECK(replay.prefetched() == 4);
  CHECK(replay.replays() == 3);
  CHECK(replay.unused_prefetches() == 0);
}

TEST_CASE("a SIGINT during a generation stops the run once that generation is logged, and --resume completes it",
          "[tune][generation][resume]") {
  const test::ToyProblem p = problem("cmaes", 300);  // 7 points a generation
  TuneRunOptions options;
  options.seed = 6;
  CountingCost plain;
  make_cost(plain, true);
  const TuneSummary full = run_tuner(p.space, plain.cost, p.settings, options);

  std::atomic<bool> interrupt{false};
  MemoryCheckpoint log;
  options.log = &log;
  options.interrupt = &interrupt;
  CountingCost stopping;
  make_cost(stopping, true);
  const auto batch = stopping.cost.evaluate_many;
  stopping.cost.evaluate_many = [&](const std::vector<ControllerSpec>& cs) {
    if (stopping.batches.size() == 3) interrupt = true;  // "Ctrl-C" while the 4th batch runs
    return batch(cs);
  };
  const TuneSummary cut = run_tuner(p.space, stopping.cost, p.settings, options);
  CHECK(cut.interrupted);
  CHECK(cut.history.size() == 4 * 7);  // the generation in progress finished and was logged
  CHECK(log.records.size() == 4 * 7);

  MemoryCheckpoint resume;
  resume.to_replay = log.records;
  options.log = &resume;
  options.interrupt = nullptr;
  CountingCost rest;
  make_cost(rest, true);
  const TuneSummary resumed = run_tuner(p.space, rest.cost, p.settings, options);
  check_same_history(full, resumed);
  CHECK(resumed.replayed == 4 * 7);
}
