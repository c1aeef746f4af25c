// Evaluator::evaluate_many against evaluate(): several controllers at once, over both
// backends and 1, 2 and 3 threads, give each controller's own Evaluation bit for bit
// (cost, every aggregate, every scenario's status and objectives), also where a
// generation runs its candidates side by side in the lanes of a batch (lanes across
// candidates), at every batch width, with the count of runs that takes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <string>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "evaluate/evaluator.hpp"
#include "sim/batch_simulation.hpp"
#include "study/study.hpp"
#include "support/controller_variants.hpp"
#include "support/paper_controller_section.hpp"

using namespace smctune;

namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void check_same(const Evaluation& a, const Evaluation& b) {
  CHECK(same_bits(a.cost, b.cost));
  CHECK(a.failures == b.failures);
  CHECK(same_bits(a.success_rate, b.success_rate));
  REQUIRE(a.term_values.size() == b.term_values.size());
  for (std::size_t j = 0; j < a.term_values.size(); ++j) CHECK(same_bits(a.term_values[j], b.term_values[j]));
  for (std::size_t k = 0; k < objective_count; ++k) {
    CHECK(same_bits(a.aggregated[k].mean, b.aggregated[k].mean));
    CHECK(same_bits(a.aggregated[k].max, b.aggregated[k].max));
    CHECK(same_bits(a.aggregated[k].p90, b.aggregated[k].p90));
    CHECK(same_bits(a.aggregated[k].cvar90, b.aggregated[k].cvar90));
  }
  REQUIRE(a.scenarios.size() == b.scenarios.size());
  for (std::size_t i = 0; i < a.scenarios.size(); ++i) {
    CHECK(a.scenarios[i].status == b.scenarios[i].status);
    for (std::size_t k = 0; k < objective_count; ++k) CHECK(same_bits(a.scenarios[i].values[k], b.scenarios[i].values[k]));
  }
}

}  // namespace

TEST_CASE("evaluate_many gives each controller's evaluate() bits at any thread count and backend", "[evaluator][many]") {
  for (const std::string backend : {"scalar", "batch"}) {
    DYNAMIC_SECTION(backend) {
      Study study = load_study(std::string(SMCTUNE_SOURCE_DIR) + "/studies/tune-pendulum.toml");
      apply_override(study, "horizon=1.5");
      EvaluationInputs inputs = evaluation_inputs(study);
      inputs.scenario_set = "robust";
      inputs.backend.backend = backend == "batch" ? EvaluatorBackend::batch : EvaluatorBackend::scalar;
      const Evaluator evaluator(inputs);
      REQUIRE(evaluator.scenario_set().scenarios.size() == 64);
      CHECK((evaluator.backend() == EvaluatorBackend::batch) == (backend == "batch"));  // x86-64 has SSE2 at least
      // Five candidates: the paper's gains, two stronger, one weaker, one that falls.
      std::vector<ControllerSpec> cs(5, evaluator.baseline_controller());
      cs[1].gains.k *= 2.0;
      cs[2].surfaces.lambda1 *= 1.3;
      cs[3].gains.k1 *= 0.5;
      cs[4].u_max = 1e-3;  // too little force: every pendulum falls
      std::vector<Evaluation> one;
      for (const ControllerSpec& c : cs) one.push_back(evaluator.evaluate(c, LawKind::pdprl));
      CHECK(one[4].failures == 64);
      for (int threads : {1, 2, 3}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
        const std::vector<Evaluation> many = evaluator.evaluate_many(cs, LawKind::pdprl);
        REQUIRE(many.size() == cs.size());
        for (std::size_t j = 0; j < cs.size(); ++j) {
          INFO(threads << " threads, candidate " << j);
          check_same(one[j], many[j]);
        }
      }
      CHECK(evaluator.evaluate_many({}, LawKind::pdprl).empty());
    }
  }
}

namespace {

// A rig study (encoder steps and measurement noise) of 1 scenario and of 18 (3 angles x
// no, sine and noise disturbance x m1 -20 % and +20 %: at 8 lanes two full batches and a
// partial one of 2, the noise scenarios of a perturbed plant; at 4, four and 2; at 2, full).
Study lanes_study() {
  return parse_study(R"([study]
name = "lanes"
seed = 3
[plant]
type = "cart_pendulum"
[initial]
x1_deg = -30.0
[simulation]
Ts = 1e-3
horizon = 1.0
)" + test::paper_controller_section() + R"([rig]
x1_counts_per_rev = 4096
x1_noise_std = 1e-3
x3_resolution = 5e-5
velocity = "filtered_difference"
velocity_tau = 5e-3
[scenarios]
default = "mixed"
[scenarios.disturbances]
none = []
sine = [{ type = "sine", amplitude = 0.2, omega = 1.0 }]
noise = [{ type = "noise", rms = 0.1, omega_c = 10.0, components = 8 }]
[[scenarios.sets.mixed]]
x1_deg = [-30.0, 9.0, 27.0]
[[scenarios.sets.mixed]]
disturbance = ["none", "sine", "noise"]
[[scenarios.sets.mixed]]
m1 = { relative = 0.2 }
[[scenarios.sets.one]]
x1_deg = [20.0]
[[scenarios.sets.one]]
disturbance = ["sine"]
[objective.terms]
settling_time_x1 = { weight = 1.0, aggregate = "mean", scale = "baseline" }
chattering_tv = { weight = 0.5, aggregate = "mean", scale = "baseline" }
)",
                     "lanes.toml");
}

std::size_t ceil_div(std::size_t a, std::size_t b) { return (a + b - 1) / b; }

}  // namespace

TEST_CASE("lanes across candidates: a generation fills a partial batch's free lanes with other candidates, same bits",
          "[evaluator][many][lanes]") {
  const Study study = lanes_study();
  for (int width : available_batch_widths()) {
    for (const std::string set : {"one", "mixed"}) {
      EvaluationInputs inputs = evaluation_inputs(study);
      inputs.scenario_set = set;
      inputs.backend = {EvaluatorBackend::batch, width};
      const Evaluator evaluator(inputs);
      const std::size_t n = evaluator.scenario_set().scenarios.size(), W = static_cast<std::size_t>(width);
      REQUIRE(n == (set == "one" ? 1u : 18u));
      // Full batches per candidate and the partial one's scenarios: at width 16 a group's
      // full sixteens run at 16, the rest in batches of 8, and the replicas (chunks of
      // candidates) have 8 lanes (Wr).
      const std::size_t Wr = std::min<std::size_t>(W, 8);
      const std::size_t full = n / W + (n % W) / Wr, partial = (n % W) % Wr;
      for (std::size_t m : {1u, 2u, 3u, 9u, 12u}) {
        std::vector<ControllerSpec> cs;
        for (std::size_t j = 0; j < m; ++j) cs.push_back(test::controller_variant(evaluator.baseline_controller(), j));
        if (m >= 3) {  // a candidate whose sampled loop is unstable (k Ts >> 2), beside ones that hold
          ReachingGains& g = cs[1].gains;
          g.k *= 1e4, g.k1 *= 1e4, g.k2 *= 1e4, g.eps1 *= 1e4, g.eps2 *= 1e4;
        }
        std::vector<Evaluation> one;
        for (const ControllerSpec& c : cs) one.push_back(evaluator.evaluate(c, LawKind::pdprl));
        if (m >= 3) {
          CHECK(one[1].failures > 0);
          CHECK(one[0].failures < n);
        }
        for (std::size_t threads : {1u, 2u}) {
          tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
          // The runs: each candidate's full batches, and the partial batch's scenarios
          // once per chunk of candidates (at least ceil(m / W) chunks, at least one per
          // thread while there are candidates) where that takes fewer runs than one per candidate.
          const std::size_t cores = std::min<std::size_t>(threads, static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()));
          const std::size_t chunks = std::max(ceil_div(m, Wr), std::min(m, cores));
          const bool packs = partial > 0 && partial * chunks < m;
          const std::size_t expected = m * full + (partial == 0 ? 0 : packs ? partial * chunks : m);
          INFO("width " << width << ", set " << set << ", " << m << " candidates, " << threads << " threads");
          CHECK(evaluator.generation_run_count(cs, LawKind::pdprl) == expected);
          const std::vector<Evaluation> many = evaluator.evaluate_many(cs, LawKind::pdprl);
          REQUIRE(many.size() == m);
          for (std::size_t j = 0; j < m; ++j) {
            INFO(threads << " threads, candidate " << j);
            check_same(one[j], many[j]);
          }
        }
        // Candidates that a batch cannot hold side by side (another u_max): one run per unit.
        if (m >= 2) {
          std::vector<ControllerSpec> apart = cs;
          apart.back().u_max = 40.0;
          CHECK(evaluator.generation_run_count(apart, LawKind::pdprl) == m * (full + (partial > 0 ? 1 : 0)));
          const std::vector<Evaluation> many = evaluator.evaluate_many(apart, LawKind::pdprl);
          check_same(one.front(), many.front());
          check_same(evaluator.evaluate(apart.back(), LawKind::pdprl), many.back());
        }
      }
    }
  }
}
