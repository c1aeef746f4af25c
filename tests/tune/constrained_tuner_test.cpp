// The tuner under a requirement on a toy problem with a known constrained optimum:
// minimise f = (u - 0.8)^2 + (v - 0.8)^2 subject to g = u + v - 1 <= 0 (u, v the unit-box
// coordinates of lambda1 and gamma1). The constraint is active: the optimum is
// u = v = 0.5, f = 0.18 (the projection of (0.8, 0.8) onto u + v = 1). Reached by a stage
// with NLopt inequality constraints (COBYLA) and by feasibility-first ranking (an
// unconstrained simplex search), each from a feasible start.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "study/study.hpp"
#include "tune/tuner.hpp"

using namespace smctune;

namespace {

const std::string kStudy = R"([study]
name = "toy"
[controller]
laws = ["pdprl"]
k = 2.0
k1 = 2.0
k2 = 6.0
eps1 = 5.0
eps2 = 5.0
lambda1 = 1.45
gamma1 = 1.14
[tune.free]
lambda1 = { lower = 0.5, upper = 10.0 }
gamma1 = { lower = 1.05, upper = 1.95 }
)";

double u_of(const ControllerSpec& c) { return (c.surfaces.lambda1 - 0.5) / 9.5; }
double v_of(const ControllerSpec& c) { return (c.surfaces.gamma1 - 1.05) / 0.9; }

TuningCost constrained_toy() {
  TuningCost cost;
  cost.objective_names = {"f"};
  cost.constraint_names = {"g0_sum"};
  cost.evaluate = [](const ControllerSpec& c) {
    const double u = u_of(c), v = v_of(c);
    const double f = (u - 0.8) * (u - 0.8) + (v - 0.8) * (v - 0.8);
    return CostSample{f, {f}, {u + v - 1.0}};
  };
  return cost;
}

}  // namespace

TEST_CASE("a constrained NLopt stage and feasibility-first ranking reach the known constrained optimum", "[tune][requirements]") {
  struct Case {
    std::string algorithm;
    long evaluations;
    std::string handling;
    double tolerance;  // on u and v
  };
  const std::vector<Case> cases = {
      {"LN_COBYLA", 400, "nlopt inequality constraints", 1e-4},
      {"LN_SBPLX", 1500, "feasibility-first ranking", 2e-3},
      {"LN_NELDERMEAD", 1500, "feasibility-first ranking", 2e-3},
  };
  for (const Case& c : cases) {
    DYNAMIC_SECTION(c.algorithm) {
      const Study study = parse_study(kStudy + "[[tune.stage]]\nalgorithm = \"" + c.algorithm +
                                          "\"\nmax_evaluations = " + std::to_string(c.evaluations) + "\n",
                                      "toy.toml");
      const TuneSettings settings = study.tune.value();
      const ParameterSpace space = ParameterSpace::build(study.controller, study.fixed_time, settings);
      const TuneSummary s = run_tuner(space, constrained_toy(), settings, TuneRunOptions{});
      REQUIRE(s.stages.size() == 1);
      CHECK(s.stages[0].constraint_handling == c.handling);
      const ControllerSpec best = space.controller(s.best_decision);
      INFO("u = " << u_of(best) << ", v = " << v_of(best) << ", f = " << s.best_cost);
      CHECK(s.best_feasible);
      CHECK(s.best_violation == 0.0);
      CHECK(u_of(best) + v_of(best) <= 1.0);
      CHECK(std::abs(u_of(best) - 0.5) < c.tolerance);
      CHECK(std::abs(v_of(best) - 0.5) < c.tolerance);
      CHECK(s.best_cost == Approx(0.18).margin(4 * c.tolerance));
      // Unconstrained, the same stage goes past the limit to (0.8, 0.8): the requirement
      // is what holds it back.
      TuningCost free = constrained_toy();
      free.constraint_names.clear();
      const auto inner = free.evaluate;
      free.evaluate = [inner](const ControllerSpec& x) {
        CostSample sample = inner(x);
        sample.constraints.clear();
        return sample;
      };
      const TuneSummary u = run_tuner(space, free, settings, TuneRunOptions{});
      CHECK(u.best_cost < 0.01);
    }
  }
}
