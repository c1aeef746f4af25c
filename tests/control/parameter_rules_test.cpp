// The rules of the controller's parameter structs (ReachingGains, SurfaceParams,
// ObserverGains: each Validate()): the defaults obey every rule, each rule's boundary is
// where the docs/parameters.md table puts it (open bounds refused, the inside accepted),
// the violation names the parameter by its study key, and a NaN breaks every rule.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "control/observer.hpp"
#include "control/reaching_gains.hpp"
#include "control/sliding_surfaces.hpp"

using namespace smctune;

namespace {

// Sets `field` to `v` in a default T and returns T's violation.
template <class T>
Validation with(double T::*field, double v) {
  T t{};
  t.*field = v;
  return t.Validate();
}

// lo < x (and x < hi when hi is finite) is the rule: the bounds and beyond refused, the
// inside accepted, NaN refused; the violation's key is `key` and its rule `rule`.
template <class T>
void check_open(double T::*field, const std::string& key, double lo, double hi, const std::string& rule) {
  INFO(key);
  for (double bad : {lo, lo - 1.0, std::numeric_limits<double>::quiet_NaN()}) {
    const Validation v = with(field, bad);
    REQUIRE(v);
    CHECK(v->key == key);
    CHECK(v->rule == rule);
  }
  if (std::isfinite(hi)) {
    CHECK(with(field, hi));
    CHECK(with(field, hi + 1.0));
  }
  const double inside = std::isfinite(hi) ? 0.5 * (lo + hi) : lo + 0.5;
  CHECK_FALSE(with(field, inside));
}

}  // namespace

TEST_CASE("reaching gains, surfaces, observer gains: defaults obey their rules", "[control][rules]") {
  CHECK_FALSE(ReachingGains{}.Validate());
  CHECK_FALSE(SurfaceParams{}.Validate());
  CHECK_FALSE(ObserverGains{}.Validate());
}

TEST_CASE("reaching gains: every rule at its boundary", "[control][rules]") {
  const double inf = std::numeric_limits<double>::infinity();
  check_open(&ReachingGains::k, "k", 0.0, inf, "k > 0");
  check_open(&ReachingGains::k1, "k1", 0.0, inf, "k1 > 0");
  check_open(&ReachingGains::k2, "k2", 0.0, inf, "k2 > 0");
  check_open(&ReachingGains::eps1, "eps1", 0.0, inf, "eps1 > 0");
  check_open(&ReachingGains::eps2, "eps2", 0.0, inf, "eps2 > 0");
  check_open(&ReachingGains::alpha1, "alpha1", 0.0, 1.0, "0 < alpha1 < 1");
  check_open(&ReachingGains::alpha2, "alpha2", 1.0, inf, "alpha2 > 1");
  check_open(&ReachingGains::beta1, "beta1", 1.0, inf, "beta1 > 1");
  check_open(&ReachingGains::beta2, "beta2", 0.0, 1.0, "0 < beta2 < 1");
  check_open(&ReachingGains::r, "r", 1.0, inf, "r > 1");
  check_open(&ReachingGains::r1, "r1", 0.0, 1.0, "0 < r1 < 1");
  // The first broken rule in the table's order, its value with 17 digits.
  ReachingGains two;
  two.k1 = -0.1;
  two.beta2 = 2.0;
  const Validation v = two.Validate();
  REQUIRE(v);
  CHECK(v->key == "k1");
  CHECK(v->value == "-0.10000000000000001");
}

TEST_CASE("surfaces and observer gains: every rule at its boundary", "[control][rules]") {
  const double inf = std::numeric_limits<double>::infinity();
  check_open(&SurfaceParams::lambda1, "lambda1", 0.0, inf, "lambda1 > 0");
  check_open(&SurfaceParams::lambda2, "lambda2", 0.0, inf, "lambda2 > 0");
  check_open(&SurfaceParams::gamma1, "gamma1", 1.0, 2.0, "1 < gamma1 < 2");
  check_open(&SurfaceParams::gamma2, "gamma2", 1.0, 2.0, "1 < gamma2 < 2");
  check_open(&SurfaceParams::p, "p", 0.0, 1.0, "0 < p < 1");
  check_open(&SurfaceParams::phi_s, "phi_s", 0.0, inf, "phi_s > 0");
  check_open(&ObserverGains::obs_a, "obs_a", 0.0, inf, "obs_a > 0");
  check_open(&ObserverGains::obs_b, "obs_b", 0.0, inf, "obs_b > 0");
}
