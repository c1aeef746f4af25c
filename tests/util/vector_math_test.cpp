// The batch kernels' transcendental functions (util/vector_math.hpp: glibc's libmvec,
// else xsimd's), at the 2-lane SSE2 width every x86-64 runs (this file is compiled for
// plain x86-64; the 4- and 8-lane variants are exercised through the kernels by
// batch_simulation_test.cpp). Checked against the correctly rounded result of the long
// double functions: within the 4 ulp glibc documents, special values as libm's (what
// PowersOf and the loop's non-finite checks rely on), and the lanes independent.
#include <catch2/catch.hpp>

#if defined(__x86_64__)
#include <xsimd/xsimd.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "util/lane_math.hpp"
#include "util/vector_math.hpp"

namespace {

using smctune::VectorMath;
using B = xsimd::batch<double, xsimd::sse2>;
using M = VectorMath<B>;

// Distance in units in the last place between two finite doubles of any sign.
std::int64_t ulp_distance(double a, double b) {
  const auto ordered = [](double x) {
    std::int64_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

B lanes_of(double lane0, double lane1) {
  alignas(16) const double in[2] = {lane0, lane1};
  return B::load_aligned(in);
}

double lane(const B& v, int i) {
  alignas(16) double out[2];
  v.store_aligned(out);
  return out[i];
}

template <class F, class R>
std::int64_t worst_ulp(F&& f, R&& reference, double lo, double hi) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(lo, hi);
  std::int64_t worst = 0;
  for (int k = 0; k < 4000; ++k) {
    const double x0 = u(rng), x1 = u(rng);
    const B y = f(lanes_of(x0, x1));
    for (int i = 0; i < 2; ++i) {
      const double x = i == 0 ? x0 : x1;
      const std::int64_t d = ulp_distance(lane(y, i), static_cast<double>(reference(static_cast<long double>(x))));
      if (d > worst) worst = d;
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("vector sin, cos, exp, log are within 4 ulp of the correctly rounded value", "[batch][vector_math]") {
  CHECK(worst_ulp([](const B& x) { return M::sin(x); }, [](long double x) { return sinl(x); }, -50.0, 50.0) <= 4);
  CHECK(worst_ulp([](const B& x) { return M::cos(x); }, [](long double x) { return cosl(x); }, -50.0, 50.0) <= 4);
  CHECK(worst_ulp([](const B& x) { return M::exp(x); }, [](long double x) { return expl(x); }, -30.0, 30.0) <= 4);
  CHECK(worst_ulp([](const B& x) { return M::log(x); }, [](long double x) { return logl(x); }, 1e-6, 1e3) <= 4);
  // The disturbance's arguments omega t + phase reach a few hundred rad.
  CHECK(worst_ulp([](const B& x) { return M::sin(x); }, [](long double x) { return sinl(x); }, 100.0, 1000.0) <= 4);
}

TEST_CASE("vector maths keeps libm's special values", "[batch][vector_math]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(lane(M::log(lanes_of(0.0, 1.0)), 0) == -inf);
  CHECK(lane(M::log(lanes_of(0.0, 1.0)), 1) == 0.0);
  CHECK(std::isnan(lane(M::log(lanes_of(-1.0, 1.0)), 0)));
  CHECK(lane(M::exp(lanes_of(-inf, 0.0)), 0) == 0.0);
  CHECK(lane(M::exp(lanes_of(-inf, 0.0)), 1) == 1.0);
  CHECK(lane(M::exp(lanes_of(1000.0, -1000.0)), 0) == inf);
  CHECK(lane(M::exp(lanes_of(1000.0, -1000.0)), 1) == 0.0);
  CHECK(std::isnan(lane(M::exp(lanes_of(nan, 0.0)), 0)));
  CHECK(std::isnan(lane(M::sin(lanes_of(nan, 0.0)), 0)));
  CHECK(std::isnan(lane(M::cos(lanes_of(inf, 0.0)), 0)));
  CHECK(lane(M::sin(lanes_of(nan, 0.0)), 1) == 0.0);  // a NaN lane leaves its neighbour alone
  // PowersOf: 0^e = 0 for e > 0 (exp(e log 0) = exp(-inf)), NaN stays NaN.
  const smctune::PowersOf<B> powers(lanes_of(0.0, nan));
  CHECK(lane(powers(0.4), 0) == 0.0);
  CHECK(std::isnan(lane(powers(0.4), 1)));
}

TEST_CASE("a lane's vector result does not depend on the other lane", "[batch][vector_math]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int k = 0; k < 1000; ++k) {
    const double x = u(rng), other = u(rng);
    CHECK(lane(M::sin(lanes_of(x, other)), 0) == lane(M::sin(lanes_of(other, x)), 1));
    CHECK(lane(M::cos(lanes_of(x, 1e6)), 0) == lane(M::cos(lanes_of(1e6, x)), 1));  // one lane on the slow reduction path
    CHECK(lane(M::exp(lanes_of(x, other)), 0) == lane(M::exp(lanes_of(other, x)), 1));
    CHECK(lane(M::log(lanes_of(std::abs(x), 0.0)), 0) == lane(M::log(lanes_of(0.0, std::abs(x))), 1));
  }
}
#endif
