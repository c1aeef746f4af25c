// The paper's cases (analysis/paper_reproduction.hpp) against properties computed
// independently of the code that reports them: the Fig. 4 curves (RK4 of s' = -R(s) on a
// 0.1 ms grid) start at s0, never rise above the stall below, and come within 2e-6 of the surface where the
// adaptive quadrature of T(s0) = ∫ ds/R(s) says (within the curve's 2 ms sampling; RK4 of
// a sign-switching rate stalls a few 1e-7 above s = 0, its stages cancelling, so "reached"
// is |s| <= 2e-6, from where every law needs well under 10 ms); the standard observer's error
// is the same for every law (its error dynamics x2_tilde' = d - d_hat do not involve u);
// the Section 3.2.1 runs start from the study's x1(0) at the printed values' order.
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/paper_reproduction.hpp"

using namespace smctune;

TEST_CASE("paper reproduction: Fig. 4 curves agree with the quadrature, the observer with itself", "[analysis][reproduce]") {
  ReproductionInputs in{SMCTUNE_SOURCE_DIR "/studies/paper-reaching.toml", SMCTUNE_SOURCE_DIR "/studies/paper-pendulum.toml",
                        SMCTUNE_SOURCE_DIR "/studies/paper-pendulum-disturbed.toml"};
  in.identify = false;
  in.comparison_results.clear();
  const PaperReproduction rep = reproduce_paper(in);

  REQUIRE(rep.fig4.size() == 9);
  REQUIRE(rep.curves.size() == 3);
  for (std::size_t c = 0; c < rep.curves.size(); ++c) {
    const ReachingCurves& curve = rep.curves[c];
    REQUIRE(curve.samples.size() > 10);
    CHECK(curve.samples.front()[0] == 0.0);
    for (int law = 0; law < 3; ++law) {
      INFO("s0 = " << curve.s0 << ", law " << law);
      CHECK(curve.samples.front()[1 + law] == curve.s0);
      double reached = -1.0;
      for (std::size_t i = 1; i < curve.samples.size(); ++i) {
        if (curve.samples[i - 1][1 + law] > 2e-6) CHECK(curve.samples[i][1 + law] <= curve.samples[i - 1][1 + law]);
        CHECK(curve.samples[i][1 + law] >= 0.0);
        if (reached < 0.0 && curve.samples[i][1 + law] <= 2e-6) reached = curve.samples[i][0];
      }
      REQUIRE(reached > 0.0);  // reached within the plotted time
      // The case of this law and s0 (law-major order): the quadrature's T(s0).
      const ReachingCase& exact = rep.fig4[3 * static_cast<std::size_t>(law) + c];
      REQUIRE(exact.time.s0 == curve.s0);
      CHECK(reached <= exact.time.exact + 2e-3 + 1e-4);
      CHECK(reached >= exact.time.exact - 1e-2);
    }
  }

  // Standard observer: the same RMS error for every law, to rounding.
  std::vector<double> standard;
  for (const ObserverCase& c : rep.section_3_2_2)
    if (c.observer == ObserverKind::standard) standard.push_back(c.result.metrics.observer_rms_error);
  REQUIRE(standard.size() == 3);
  for (double e : standard) CHECK(std::abs(e - standard.front()) <= 1e-9 * standard.front());
  CHECK(rep.observer_rms == rep.section_3_2_2[2].result.metrics.observer_rms_error);
  CHECK(rep.printed_observer_rms > 100.0 * rep.observer_rms);  // the printed (26) does not converge
  CHECK(rep.d_rms > 0.1);  // 0.2 sin t over the window: about 0.2 / sqrt(2)

  REQUIRE(rep.section_3_2_1.size() == 3);
  for (const ClosedLoopCase& c : rep.section_3_2_1) CHECK(c.spec.x0[0] == rep.measures.x1_initial);
  CHECK_FALSE(rep.identification);
  CHECK_FALSE(rep.tuned_comparison);
  CHECK(rep.claims.size() == 7);  // no tuned laws
  CHECK(rep.measures.sup_pdprl == rep.measures.fig4_sup.at("pdprl"));
}
