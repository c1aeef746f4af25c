// The identification of gamma1, gamma2, p, phi_s from settling times
// (tune/settling_identification.hpp) recovers known values: the six settling times are
// simulated at chosen values (the paper's pendulum, three laws), fed back as targets, and
// the identification must find a point that reproduces them and lies near the chosen
// one. Tolerance: |error| <= 0.08 in gamma1, gamma2 and p (8 % of their ranges) and
// within a factor 1.35 in phi_s, and an RMS residual within 0.05 s (half the 0.1 s the
// paper prints its times to; the times are read on the 1 ms grid and r is piecewise
// constant and rugged, so a budgeted search ends near, not at, r = 0).
#include <catch2/catch.hpp>

#include <cmath>

#include "sim/controller_parameters.hpp"
#include "study/study.hpp"
#include "tune/settling_identification.hpp"

using namespace smctune;

TEST_CASE("settling identification recovers chosen gamma1, gamma2, p, phi_s", "[identification]") {
  const Study study = load_study(SMCTUNE_SOURCE_DIR "/studies/paper-pendulum.toml");
  SettlingIdentificationSettings settings;
  settings.parameters = {{"gamma1", 1.01, 1.99, false}, {"gamma2", 1.01, 1.99, false}, {"p", 0.05, 0.95, false},
                         {"phi_s", 0.2, 20.0, true}};
  const std::vector<double> chosen = {1.2, 1.1, 0.5, 2.5};
  std::vector<SettlingCase> cases;
  for (LawKind law : {LawKind::fprl, LawKind::dprl, LawKind::pdprl}) {
    SettlingCase c{std::string(to_string(law)), study.closed_loop(law), 0.0, 0.0};
    const SettlingCaseResult truth = simulate_settling_case(c, settings.parameters, chosen);
    REQUIRE(truth.status == SimulationStatus::completed);
    c.pendulum = truth.pendulum;
    c.cart = truth.cart;
    cases.push_back(c);
  }
  settings.global_evaluations = 600;
  settings.starts = 0;
  settings.local_searches = 2;
  settings.local_evaluations = 100;
  settings.profile_points = 0;
  const SettlingIdentification id = identify_settling_parameters(cases, settings);
  INFO("residual " << id.residual << " s; gamma1 " << id.values[0].value << ", gamma2 " << id.values[1].value << ", p "
                   << id.values[2].value << ", phi_s " << id.values[3].value);
  CHECK(id.residual <= 0.05);
  CHECK(std::abs(id.values[0].value - chosen[0]) <= 0.08);
  CHECK(std::abs(id.values[1].value - chosen[1]) <= 0.08);
  CHECK(std::abs(id.values[2].value - chosen[2]) <= 0.08);
  CHECK(std::abs(std::log(id.values[3].value / chosen[3])) <= std::log(1.35));
  // The reported residual is that of the reported values.
  double sum = 0.0;
  for (const SettlingCase& c : cases) {
    std::vector<double> values;
    for (const auto& v : id.values) values.push_back(v.value);
    const SettlingCaseResult r = simulate_settling_case(c, settings.parameters, values);
    sum += (r.pendulum - c.pendulum) * (r.pendulum - c.pendulum) + (r.cart - c.cart) * (r.cart - c.cart);
  }
  CHECK(std::sqrt(sum / 6.0) == Approx(id.residual).margin(1e-12));
}
