// The measurement chain of a rig (sim/sensor.hpp) against hand-computed sequences:
// quantisation (mid-tread, half away from zero), bias before quantisation, delay in whole
// samples, and the white noise's statistics and determinism.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/measurement_noise.hpp"
#include "sim/sensor.hpp"

using namespace smctune;

namespace {

BasicSensor<double> make(const MeasurementSettings& m, double Ts = 1e-3, std::uint64_t stream = 7,
                         VelocityEstimate v = VelocityEstimate::exact) {
  VelocityEstimatorSettings velocity;
  velocity.kind = v;
  return BasicSensor<double>(m, velocity, Ts, LaneStreams<double>{stream});
}

}  // namespace

TEST_CASE("sensor: positions quantised to the nearest step, half away from zero, after the bias", "[sensor]") {
  MeasurementSettings m;
  m.x1.resolution = 0.1;
  m.x3.resolution = 0.5;
  m.x3.bias = 0.2;
  auto s = make(m);
  const PlantState<double> seen = s.measure(0, {0.26, 1.5, 0.05, -2.0});
  CHECK(seen[0] == Approx(0.3).epsilon(1e-15));
  CHECK(seen[2] == 0.5);    // 0.05 + 0.2 = 0.25 -> 0.5 (half away from zero)
  CHECK(seen[1] == 1.5);    // exact velocity
  CHECK(seen[3] == -2.0);
  const PlantState<double> next = s.measure(1, {-0.25, 0.0, -0.46, 0.0});
  CHECK(next[0] == Approx(-0.3).epsilon(1e-15));
  CHECK(next[2] == -0.5);   // -0.46 + 0.2 = -0.26 -> -0.5
}

TEST_CASE("sensor: a 4096-count encoder resolves 2 pi / 4096", "[sensor]") {
  MeasurementSettings m;
  m.x1.resolution = 2.0 * std::numbers::pi / 4096.0;
  auto s = make(m);
  const double q = m.x1.resolution;
  const double x = -std::numbers::pi / 3.0;
  const double seen = s.measure(0, {x, 0.0, 0.0, 0.0})[0];
  CHECK(std::abs(seen - x) <= 0.5 * q);
  CHECK(std::abs(seen / q - std::round(seen / q)) < 1e-9);
}

TEST_CASE("sensor: delay D gives y_k-D, and y_0 for the first D samples", "[sensor]") {
  MeasurementSettings m;
  m.delay_samples = 2;
  auto s = make(m, 1.0, 7, VelocityEstimate::difference);
  std::vector<double> seen, velocity;
  for (int k = 0; k < 6; ++k) {
    const PlantState<double> y = s.measure(k, {0.1 * k, 0.0, 1.0 * k * k, 0.0});
    seen.push_back(y[2]);
    velocity.push_back(y[3]);
  }
  CHECK(seen == std::vector<double>{0.0, 0.0, 0.0, 1.0, 4.0, 9.0});
  CHECK(velocity == std::vector<double>{0.0, 0.0, 0.0, 1.0, 3.0, 5.0});  // differences of the delayed y
}

TEST_CASE("sensor: white noise with the asked standard deviation, deterministic per stream", "[sensor]") {
  MeasurementSettings m;
  m.x1.noise_std = 0.01;
  auto a = make(m, 1e-3, 11), b = make(m, 1e-3, 11), c = make(m, 1e-3, 12);
  const int n = 20000;
  double sum = 0.0, sq = 0.0;
  int same_as_b = 0, same_as_c = 0;
  for (int k = 0; k < n; ++k) {
    const double va = a.measure(k, {0.5, 0.0, 0.0, 0.0})[0] - 0.5;
    same_as_b += va == b.measure(k, {0.5, 0.0, 0.0, 0.0})[0] - 0.5;
    same_as_c += va == c.measure(k, {0.5, 0.0, 0.0, 0.0})[0] - 0.5;
    sum += va;
    sq += va * va;
  }
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  CHECK(std::abs(mean) < 4.0 * 0.01 / std::sqrt(n));
  CHECK(sd == Approx(0.01).epsilon(0.03));  // 4 sigma of the sd estimate is ~2 %
  CHECK(same_as_b == n);
  CHECK(same_as_c < 5);
  // The x3 channel of the same stream is another sequence.
  CHECK(standard_normal_draw(11, 0, 5) != standard_normal_draw(11, 1, 5));
}

TEST_CASE("rig settings: every rule names its key", "[sensor]") {
  RigSettings r;
  CHECK_FALSE(r.Validate());
  CHECK(r.ideal());
  r.measurement.delay_samples = max_delay_samples + 1;
  REQUIRE(r.Validate());
  CHECK(r.Validate()->key == "delay_samples");
  r = {};
  r.actuation.rate_limit = 0.0;
  REQUIRE(r.Validate());
  CHECK(r.Validate()->key == "rate_limit");
  r = {};
  r.measurement.x3.noise_std = -1.0;
  REQUIRE(r.Validate());
  CHECK(r.Validate()->key == "x3_noise_std");
  CHECK_FALSE(r.ideal());
}
