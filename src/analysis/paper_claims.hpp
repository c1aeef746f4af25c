#pragma once
// The paper's claims, each judged by a stated rule on the numbers smctune measured
// (analysis/paper_reproduction.hpp): reproduced or not, with what was measured, and where
// the claim depends on gamma1, gamma2, p, phi_s (which the paper does not give) again at
// the identified values (docs/reports.md "reproduce").
#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/simulation.hpp"

namespace smctune {

/// Values the paper prints (read off its figures by its authors).
struct PaperReachingTimes {
  LawKind law;
  std::array<double, 3> times;  // s, from s0 = 1, 5, 50
};
inline constexpr std::array<double, 3> paper_fig4_initial = {1.0, 5.0, 50.0};
inline constexpr std::array<PaperReachingTimes, 3> paper_fig4 = {{{LawKind::fprl, {0.18, 0.41, 1.3}},
                                                                 {LawKind::dprl, {0.18, 0.37, 0.51}},
                                                                 {LawKind::pdprl, {0.24, 0.32, 0.5}}}};
struct PaperClosedLoopTimes {
  LawKind law;
  double pendulum, cart;  // convergence times of Section 3.2.1 (s)
};
inline constexpr std::array<PaperClosedLoopTimes, 3> paper_section_3_2_1 = {{{LawKind::fprl, 6.5, 6.7},
                                                                            {LawKind::dprl, 6.4, 6.9},
                                                                            {LawKind::pdprl, 6.2, 6.5}}};

/// What the claims judge, gathered from the reproduction's cases.
struct ClaimMeasures {
  std::map<std::string, std::array<double, 3>> fig4_exact;   // law -> exact T(s0) at s0 = 1, 5, 50 (s)
  std::map<std::string, double> fig4_sup;                    // law -> sup T (fixed-time laws) (s)
  std::map<std::string, ClosedLoopMetrics> closed_loop;      // law -> Section 3.2.1 at the shipped values
  std::map<std::string, ClosedLoopMetrics> identified_loop;  // the same at the identified values (or empty)
  double x1_initial = 0.0;                                   // rad
  double observer_rms = 0.0, printed_observer_rms = 0.0, d_rms = 0.0;  // Section 3.2.2, PDPRL
  std::map<std::string, std::pair<double, bool>> tuned_laws; // law -> held-out cost, feasible (all three or none)
  double sup_pdprl = 0.0, printed_22 = 0.0, corrected_22 = 0.0;  // s
  double Ts = 0.0;                                           // the reaching study's sample period (s)
};

/// One claim of the paper, judged by `rule`.
struct Claim {
  std::string claim, rule, measured, measured_identified;
  bool holds = false;
  std::optional<bool> holds_identified;  // set where the claim depends on the identified values
};

/// The claims in the report's order: the PDPRL reaches fastest (Fig. 4); converges fastest;
/// reduces chattering; the printed convergence times; minor overshoot; the observer; the
/// PDPRL the better law once each is tuned (when tuned_laws has all three); the bound (22).
std::vector<Claim> paper_claims(const ClaimMeasures& measures);

}  // namespace smctune
