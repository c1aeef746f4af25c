// The front-finding methods of `smctune pareto` (tune/pareto_methods.hpp) on ZDT1, whose
// front is known in closed form: f1 = x1, g = 1 + 9 sum_{i>=2} x_i / (n - 1),
// f2 = g (1 - sqrt(f1 / g)); the front is g = 1, f2 = 1 - sqrt(f1), f1 in [0, 1], and the
// area it dominates in the unit box is 1 - int_0^1 (1 - sqrt x) dx = 2/3.
// The decision vector reaches the function through the project's parameter space
// (linear coordinates) and back, as in a study.
#include <catch2/catch.hpp>

#include <cmath>

#include "tune/pareto_front.hpp"
#include "tune/pareto_methods.hpp"

using namespace smctune;

namespace {

ParetoLawProblem zdt1_problem(std::size_t n) {
  static const char* const names[] = {"lambda1", "lambda2", "gamma1", "gamma2", "p", "phi_s"};
  static const double lower[] = {1.0, 0.5, 1.01, 1.01, 0.05, 0.5};
  static const double upper[] = {10.0, 5.0, 1.99, 1.99, 0.95, 10.0};
  ParetoLawProblem p;
  p.law = LawKind::dprl;
  p.settings.law = LawKind::dprl;
  for (std::size_t i = 0; i < n; ++i) p.settings.free.push_back({names[i], lower[i], upper[i], false, ""});
  TuneStage stage;
  stage.algorithm = "LN_COBYLA";
  stage.max_evaluations = 100;
  p.settings.stages = {stage};
  p.space = ParameterSpace::build(ControllerSpec{}, false, p.settings);
  p.reference = {1.0, 1.0};
  const ParameterSpace space = p.space;
  p.evaluate = [space](const ControllerSpec& c) {
    const auto y = space.decision(c);
    const double n1 = static_cast<double>(y.size() - 1);
    double sum = 0.0;
    for (std::size_t i = 1; i < y.size(); ++i) sum += y[i];
    const double g = 1.0 + 9.0 * sum / n1;
    ParetoSample s;
    s.objectives = {y[0], g * (1.0 - std::sqrt(y[0] / g))};
    return s;
  };
  return p;
}

std::vector<ObjectivePair> archive_front(const ParetoRunLog& run) {
  std::vector<ObjectivePair> all;
  for (const auto& s : run.samples()) all.push_back(s.objectives);
  std::vector<ObjectivePair> front;
  for (std::size_t i : non_dominated(all)) front.push_back(all[i]);
  return front;
}

// Distance in f2 of a point above the analytic front.
double gap(const ObjectivePair& f) { return f[1] - (1.0 - std::sqrt(std::max(0.0, f[0]))); }

}  // namespace

TEST_CASE("NSGA-II finds ZDT1's front: points on it, hypervolume within 1 % of 2/3", "[pareto][zdt1]") {
  const ParetoLawProblem p = zdt1_problem(4);
  ParetoSettings settings;
  settings.population = 40;
  settings.budget = 8000;
  ParetoRunLog run(p, nullptr, settings.budget, nullptr);
  run_pareto_method(ParetoMethod::nsga2, settings, 7, run, nullptr);
  CHECK(run.samples().size() == 8000);
  const auto front = archive_front(run);
  REQUIRE(front.size() >= 50);
  double worst = 0.0;
  for (const auto& f : front) worst = std::max(worst, gap(f));
  CHECK(worst < 0.02);
  const double hv = normalised_hypervolume(front, {1.0, 1.0});
  CHECK(hv == Approx(2.0 / 3.0).epsilon(0.01));
  CHECK(hv <= 2.0 / 3.0 + 1e-9);  // no point below the true front
}

TEST_CASE("the epsilon constraint lands each solve on ZDT1's front", "[pareto][zdt1]") {
  const ParetoLawProblem p = zdt1_problem(4);
  ParetoSettings settings;
  settings.epsilon_points = 80;
  settings.budget = 84 * 60;
  ParetoRunLog run(p, nullptr, settings.budget, nullptr);
  run_pareto_method(ParetoMethod::epsilon, settings, 3, run, nullptr);
  const auto front = archive_front(run);
  REQUIRE(front.size() >= 80);
  // The fast anchor ends at the bound f1 = 0 with any g: non-dominated (nothing else has
  // f1 = 0) but only weakly Pareto optimal. Every other point must lie on the front.
  double worst = 0.0;
  std::size_t at_bound = 0;
  for (const auto& f : front) {
    if (f[0] == 0.0) ++at_bound;
    else worst = std::max(worst, gap(f));
  }
  CHECK(at_bound <= 1);
  CHECK(worst < 0.02);
  const double hv = normalised_hypervolume(front, {1.0, 1.0});
  CHECK(hv <= 2.0 / 3.0 + 1e-9);
  CHECK(hv == Approx(2.0 / 3.0).epsilon(0.01));
}
