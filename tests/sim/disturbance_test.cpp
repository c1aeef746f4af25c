// Disturbance terms: values of the deterministic terms, and the seeded band-limited
// noise's RMS, band limit and reproducibility.
#include <catch2/catch.hpp>

#include <cmath>

#include "sim/disturbance.hpp"

using namespace smctune;

TEST_CASE("constant, step and sine terms add up", "[disturbance]") {
  DisturbanceTerm c{.kind = DisturbanceTerm::Kind::constant, .value = 0.1};
  DisturbanceTerm s{.kind = DisturbanceTerm::Kind::step, .value = -0.3, .t_step = 2.0};
  DisturbanceTerm w{.kind = DisturbanceTerm::Kind::sine, .amplitude = 0.2, .omega = 3.0, .phase = 0.5};
  const Disturbance d({c, s, w});
  CHECK(d.evaluate(1.0) == Approx(0.1 + 0.2 * std::sin(3.0 + 0.5)));
  CHECK(d.evaluate(2.5) == Approx(0.1 - 0.3 + 0.2 * std::sin(7.5 + 0.5)));
  CHECK(Disturbance().evaluate(4.0) == 0.0);
}

TEST_CASE("band-limited noise: RMS, band limit, seeded", "[disturbance]") {
  DisturbanceTerm n{.kind = DisturbanceTerm::Kind::noise, .rms = 0.1, .omega_c = 20.0, .components = 64, .seed = 7};
  const Disturbance d({n});
  double sq = 0.0, max_rate = 0.0;
  const double dt = 1e-3;
  const int count = 200000;  // 200 s
  double previous = d.evaluate(0.0);
  for (int i = 1; i <= count; ++i) {
    const double v = d.evaluate(i * dt);
    sq += v * v;
    max_rate = std::max(max_rate, std::abs(v - previous) / dt);
    previous = v;
  }
  CHECK(std::sqrt(sq / count) == Approx(0.1).epsilon(0.1));
  // Band limit: |d'| <= sum_j A omega_j <= rms sqrt(2M) omega_c.
  CHECK(max_rate <= 0.1 * std::sqrt(2.0 * 64) * 20.0);
  DisturbanceTerm same = n, other = n;
  other.seed = 8;
  CHECK(Disturbance({same}).evaluate(3.21) == d.evaluate(3.21));
  CHECK(Disturbance({other}).evaluate(3.21) != d.evaluate(3.21));
}
