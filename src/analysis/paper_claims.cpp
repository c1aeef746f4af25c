#include "analysis/paper_claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "util/number_text.hpp"

namespace smctune {
namespace {

std::string fmt(double v, const char* format = "%.4g") { return number_text(v, format); }

// A closed-loop claim's check on one set of per-law metrics: whether it holds, and what was measured.
using LoopCheck = std::function<bool(const std::map<std::string, ClosedLoopMetrics>&, std::string& measured)>;

std::string law_min(const std::map<std::string, double>& by_law) {
  return std::min_element(by_law.begin(), by_law.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
}

std::map<std::string, double> per_law(const std::map<std::string, ClosedLoopMetrics>& loop, double ClosedLoopMetrics::*member) {
  std::map<std::string, double> out;
  for (const auto& [law, m] : loop) out[law] = m.*member;
  return out;
}

// A claim on the closed loop, checked at the shipped values and, when the identification
// ran, at the identified ones.
Claim loop_claim(std::string claim, std::string rule, const LoopCheck& check, const ClaimMeasures& rep) {
  Claim c{std::move(claim), std::move(rule), "", "", false, {}};
  c.holds = check(rep.closed_loop, c.measured);
  if (!rep.identified_loop.empty()) c.holds_identified = check(rep.identified_loop, c.measured_identified);
  return c;
}

bool converges_fastest(const std::map<std::string, ClosedLoopMetrics>& loop, std::string& measured) {
  const auto pend = per_law(loop, &ClosedLoopMetrics::settling_time_x1), cart = per_law(loop, &ClosedLoopMetrics::settling_time_x3);
  measured = "fastest pendulum: " + law_min(pend) + " (" + fmt(pend.at(law_min(pend))) + " s), fastest cart: " + law_min(cart) +
             " (" + fmt(cart.at(law_min(cart))) + " s); PDPRL " + fmt(pend.at("pdprl")) + " / " + fmt(cart.at("pdprl")) + " s";
  return law_min(pend) == "pdprl" && law_min(cart) == "pdprl";
}

bool times_as_printed(const std::map<std::string, ClosedLoopMetrics>& loop, std::string& measured) {
  double worst = 0.0;
  std::string all;
  for (const auto& row : paper_section_3_2_1) {
    const ClosedLoopMetrics& m = loop.at(std::string(to_string(row.law)));
    worst = std::max({worst, std::abs(m.settling_time_x1 - row.pendulum), std::abs(m.settling_time_x3 - row.cart)});
    all += (all.empty() ? "" : ", ") + std::string(to_string(row.law)) + " " + fmt(m.settling_time_x1, "%.2f") + "/" +
           fmt(m.settling_time_x3, "%.2f");
  }
  measured = all + " s; largest error " + fmt(worst) + " s";
  return worst <= 0.1;
}

}  // namespace

std::vector<Claim> paper_claims(const ClaimMeasures& rep) {
  std::vector<Claim> claims;
  {  // 1. PDPRL reaches fastest (Fig. 4).
    Claim c{"the PDPRL reaches the surface fastest (Fig. 4)", "exact T(s0) of the PDPRL below the FPRL's and the DPRL's at s0 = 1, 5, 50", "", "", true, {}};
    for (std::size_t i = 0; i < 3; ++i) {
      const double p = rep.fig4_exact.at("pdprl")[i], f = rep.fig4_exact.at("fprl")[i], d = rep.fig4_exact.at("dprl")[i];
      c.holds = c.holds && p < f && p < d;
      c.measured += (i ? "; " : "") + std::string("s0 = ") + fmt(paper_fig4_initial[i], "%g") + ": " + fmt(p) + " vs " + fmt(f) + ", " + fmt(d) + " s";
    }
    claims.push_back(c);
  }
  claims.push_back(loop_claim("the PDPRL converges fastest in the closed loop (Section 3.2.1)",
                              "PDPRL's pendulum and cart settling times the least of the three laws", converges_fastest, rep));
  const double Ts = rep.Ts;
  claims.push_back(loop_claim("the PDPRL reduces chattering (Section 3.2.1)",
                              "total variation of u of the PDPRL the least of the three laws",
                              [Ts](const std::map<std::string, ClosedLoopMetrics>& loop, std::string& measured) {
                                const auto tv = per_law(loop, &ClosedLoopMetrics::chattering_tv);
                                measured = "TV of u: PDPRL " + fmt(tv.at("pdprl")) + ", FPRL " + fmt(tv.at("fprl")) +
                                           ", DPRL " + fmt(tv.at("dprl")) + " (Ts = " + fmt(Ts) + " s)";
                                return law_min(tv) == "pdprl";
                              },
                              rep));
  claims.push_back(loop_claim("convergence times 6.2-6.9 s (pendulum/cart: PDPRL 6.2/6.5, FPRL 6.5/6.7, DPRL 6.4/6.9 s)",
                              "each of the six settling times within 0.1 s of the printed one (the printing resolution)",
                              times_as_printed, rep));
  const double x1_initial = std::abs(rep.x1_initial);
  claims.push_back(loop_claim("minor overshoot (Section 3.2.1)", "overshoot of x1 past 0 at most 10 % of |x1(0)| for every law",
                              [x1_initial](const std::map<std::string, ClosedLoopMetrics>& loop, std::string& measured) {
                                double worst = 0.0;
                                std::string law;
                                for (const auto& [name, m] : loop)
                                  if (m.overshoot_x1 / x1_initial > worst) {
                                    worst = m.overshoot_x1 / x1_initial;
                                    law = name;
                                  }
                                measured = "largest pendulum overshoot " + fmt(100.0 * worst, "%.3g") + " % of |x1(0)| (" + law + ")";
                                return worst <= 0.10;
                              },
                              rep));
  {  // 5. Observer estimates d accurately.
    Claim c{"the super-twisting observer estimates d accurately (Section 3.2.2, Fig. 10)",
            "RMS of d - d_hat over the second half at most 5 % of the RMS of d (standard super-twisting form; the "
            "printed (26) shown beside)",
            "", "", false, {}};
    const double standard = rep.observer_rms / rep.d_rms, printed = rep.printed_observer_rms / rep.d_rms;
    c.holds = standard <= 0.05;
    c.measured = "standard form " + fmt(100.0 * standard, "%.3g") + " % of RMS d; (26) as printed " +
                 fmt(100.0 * printed, "%.3g") + " % (" + (printed <= 0.05 ? "also holds" : "fails: its error dynamics do not converge") + ")";
    claims.push_back(c);
  }
  if (rep.tuned_laws.size() == 3) {  // 7. The PDPRL is the better law, once each is tuned.
    Claim c{"the PDPRL is the better law (its central claim), each law tuned under the same budget and requirements",
            "the tuned PDPRL meets the requirements and has the least cost J on the held-out set", "", "", false, {}};
    std::string best;
    for (const auto& [law, v] : rep.tuned_laws)
      if (best.empty() || v.first < rep.tuned_laws.at(best).first) best = law;
    c.holds = best == "pdprl" && rep.tuned_laws.at("pdprl").second;
    c.measured = "held-out cost: FPRL " + fmt(rep.tuned_laws.at("fprl").first) + ", DPRL " + fmt(rep.tuned_laws.at("dprl").first) +
                 ", PDPRL " + fmt(rep.tuned_laws.at("pdprl").first) + " (least: " + best + ")";
    claims.push_back(c);
  }
  {  // 6. Fixed-time bound (22).
    Claim c{"the reaching time is bounded by (22) whatever s0 (fixed time, Section 2.1.2)",
            "sup over s0 of the PDPRL's exact T(s0) below (22) as printed", "", "", false, {}};
    c.holds = rep.sup_pdprl < rep.printed_22;
    c.measured = "sup T = " + fmt(rep.sup_pdprl) + " s; (22) as printed " + fmt(rep.printed_22) + " s (" +
                 fmt(rep.printed_22 / rep.sup_pdprl, "%.3g") + "x the supremum: a valid but loose bound, its terms garbled, "
                 "docs/corrections.md), corrected (22) " + fmt(rep.corrected_22) + " s";
    claims.push_back(c);
  }
  return claims;
}

}  // namespace smctune
