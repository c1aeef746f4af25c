// Evaluator::evaluate_many against evaluate(): several controllers at once, over both
// backends and 1, 2 and 3 threads, give each controller's own Evaluation bit for bit
// (cost, every aggregate, every scenario's status and objectives).
#include <catch2/catch.hpp>

#include <bit>
#include <string>

#include <tbb/global_control.h>

#include "evaluate/evaluator.hpp"
#include "study/study.hpp"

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
