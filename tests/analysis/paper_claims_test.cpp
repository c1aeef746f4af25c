// The paper's claims (analysis/paper_claims.hpp) judged on measures built to satisfy or
// break each rule: a measure set that meets every rule reproduces every claim, and moving
// one number across its rule's threshold turns exactly that claim (and no other) to "not
// reproduced".
#include <catch2/catch.hpp>

#include <string>

#include "analysis/paper_claims.hpp"

using namespace smctune;

namespace {

ClosedLoopMetrics loop(double pendulum, double cart, double tv, double overshoot) {
  ClosedLoopMetrics m;
  m.settling_time_x1 = pendulum;
  m.settling_time_x3 = cart;
  m.chattering_tv = tv;
  m.overshoot_x1 = overshoot;
  return m;
}

// Every rule met: the PDPRL the fastest to reach and to settle at the printed times, the
// least TV, overshoot 5 % of |x1(0)|, the observer's error 1 % of d, the tuned PDPRL the
// cheapest and feasible, sup T below (22).
ClaimMeasures all_hold() {
  ClaimMeasures m;
  m.fig4_exact = {{"fprl", {0.24, 0.52, 1.25}}, {"dprl", {0.26, 0.44, 0.52}}, {"pdprl", {0.19, 0.30, 0.36}}};
  m.fig4_sup = {{"dprl", 0.53}, {"pdprl", 0.38}};
  m.x1_initial = -0.5;
  m.closed_loop = {{"fprl", loop(6.5, 6.7, 30.0, 0.025)}, {"dprl", loop(6.4, 6.9, 31.0, 0.02)},
                   {"pdprl", loop(6.2, 6.5, 20.0, 0.01)}};
  m.observer_rms = 0.0014;
  m.printed_observer_rms = 2.7;
  m.d_rms = 0.14;
  m.tuned_laws = {{"fprl", {1.2, true}}, {"dprl", {1.1, true}}, {"pdprl", {0.9, true}}};
  m.sup_pdprl = 0.38;
  m.printed_22 = 2.5;
  m.corrected_22 = 1.4;
  m.Ts = 1e-3;
  return m;
}

std::vector<bool> verdicts(const ClaimMeasures& m) {
  std::vector<bool> v;
  for (const Claim& c : paper_claims(m)) v.push_back(c.holds);
  return v;
}

}  // namespace

TEST_CASE("paper claims: every rule met reproduces every claim", "[analysis][claims]") {
  const std::vector<Claim> claims = paper_claims(all_hold());
  REQUIRE(claims.size() == 8);
  for (const Claim& c : claims) {
    INFO(c.claim << ": " << c.measured);
    CHECK(c.holds);
    CHECK_FALSE(c.holds_identified);  // no identification: no second verdict
    CHECK_FALSE(c.measured.empty());
  }
  // Without the three tuned laws the tuned-law claim is left out.
  ClaimMeasures untuned = all_hold();
  untuned.tuned_laws.clear();
  CHECK(paper_claims(untuned).size() == 7);
}

TEST_CASE("paper claims: one number across its threshold breaks its claim only", "[analysis][claims]") {
  const std::vector<bool> every(8, true);
  const auto only = [&](std::size_t broken) {
    std::vector<bool> v = every;
    v[broken] = false;
    return v;
  };
  // The order: reaches fastest, converges fastest, chattering, printed times, overshoot,
  // observer, tuned law, bound (22).
  ClaimMeasures m = all_hold();
  m.fig4_exact["pdprl"][2] = 0.53;  // above the DPRL's 0.52 at s0 = 50
  CHECK(verdicts(m) == only(0));
  m = all_hold();
  m.closed_loop["pdprl"].settling_time_x3 = 6.75;  // cart slower than the FPRL's 6.7 (and 0.25 off 6.5)
  const std::vector<bool> slower = verdicts(m);
  CHECK_FALSE(slower[1]);
  CHECK_FALSE(slower[3]);
  CHECK(slower[0]);
  CHECK(slower[2]);
  m = all_hold();
  m.closed_loop["pdprl"].settling_time_x1 = 6.31;  // still the fastest, 0.11 s off the printed 6.2
  CHECK(verdicts(m) == only(3));
  m = all_hold();
  m.closed_loop["pdprl"].chattering_tv = 31.5;
  CHECK(verdicts(m) == only(2));
  m = all_hold();
  m.closed_loop["dprl"].overshoot_x1 = 0.051;  // 10.2 % of |x1(0)| = 0.5
  CHECK(verdicts(m) == only(4));
  m = all_hold();
  m.observer_rms = 0.0071;  // 5.07 % of RMS d
  CHECK(verdicts(m) == only(5));
  m = all_hold();
  m.tuned_laws["pdprl"].second = false;  // cheapest but infeasible
  CHECK(verdicts(m) == only(6));
  m = all_hold();
  m.tuned_laws["dprl"].first = 0.8;
  CHECK(verdicts(m) == only(6));
  m = all_hold();
  m.printed_22 = 0.37;  // below the supremum: not a bound
  CHECK(verdicts(m) == only(7));
}

TEST_CASE("paper claims: the closed-loop claims are judged again at the identified values", "[analysis][claims]") {
  ClaimMeasures m = all_hold();
  m.identified_loop = m.closed_loop;
  m.identified_loop["pdprl"].chattering_tv = 40.0;  // at the identified values the PDPRL chatters most
  const std::vector<Claim> claims = paper_claims(m);
  REQUIRE(claims.size() == 8);
  for (std::size_t i : {1u, 2u, 3u, 4u}) REQUIRE(claims[i].holds_identified);
  for (std::size_t i : {0u, 5u, 6u, 7u}) CHECK_FALSE(claims[i].holds_identified);
  CHECK(*claims[1].holds_identified);
  CHECK_FALSE(*claims[2].holds_identified);
  CHECK(claims[2].holds);  // the shipped values' verdict unchanged
  CHECK(*claims[3].holds_identified);
  CHECK(*claims[4].holds_identified);
}
