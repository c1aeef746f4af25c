#pragma once
// `smctune reproduce`: the paper's cases computed from the shipped studies, side by side
// with the values the paper prints ("Sliding Mode Control of Underactuated Nonlinear
// Systems Based on Piecewise Double Power Reaching Law"). Computed here as one typed
// value; report/paper_reproduction_report.hpp writes it as report.md, reproduce.json,
// CSVs and figures. Deterministic: the same studies give the same numbers.
//
//   Fig. 4 (Section 3.1)    reaching time of s' = -R(s) from s0 = 1, 5, 50 for FPRL (35),
//                           DPRL (36), PDPRL (37): exact quadrature and rk4 simulation,
//                           against the times the paper reads off its curves.
//   Figs. 5-7 (3.2.1)       the closed loop without disturbance: settling times of pendulum
//                           and cart, chattering, for the three laws.
//   Figs. 8-10 (3.2.2)      d = 0.2 sin t: the standard super-twisting observer against
//                           the printed (26), estimate and RMS error.
//   chattering              why the PDPRL chatters more with the paper's gains (near-zero rates)
//   identification          gamma1, gamma2, p, phi_s by least squares on the six printed
//                           settling times (tune/settling_identification.hpp), then Section
//                           3.2.1 again at the identified values
//   tuned comparison        the three laws each tuned under the same budget and
//                           requirements (studies/compare-laws*.toml), when their results exist
//   claims                  each claim of the paper judged by a stated rule on the numbers
//                           above (analysis/paper_claims.hpp)
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/paper_claims.hpp"
#include "fit/fixed_time_bound.hpp"
#include "sim/reaching_time.hpp"
#include "sim/simulation.hpp"
#include "tune/settling_identification.hpp"

namespace smctune {

/// gamma1, gamma2 in [1.01, 1.99], p in [0.05, 0.95], phi_s in [0.2, 20] (log); 1500
/// GN_DIRECT_L evaluations, 24 random points, 4 local searches of 200 evaluations,
/// profiles of 7 points x 40 evaluations.
SettlingIdentificationSettings default_paper_identification();

struct ReproductionInputs {
  std::filesystem::path reaching_study;    // studies/paper-reaching.toml
  std::filesystem::path pendulum_study;    // studies/paper-pendulum.toml
  std::filesystem::path disturbed_study;   // studies/paper-pendulum-disturbed.toml
  bool identify = true;                    // identify gamma1, gamma2, p, phi_s (the slow part)
  SettlingIdentificationSettings identification = default_paper_identification();
  // Where compare-laws-<law>/tuned.json are read (the three laws tuned; empty: skipped).
  std::filesystem::path comparison_results = "results";
};

/// The reaching time of one law from one s0 (Fig. 4) and the paper's value.
struct ReachingCase {
  double paper = 0.0;                 // s, read off the paper's curve
  ReachingTimeReport time;            // exact, simulated, sup
};

/// s(t) of s' = -R(s) for FPRL, DPRL, PDPRL from one s0 (the Fig. 4 figure): RK4 with
/// h = 1e-4 s, every 20th step kept, s set to 0 once it reaches or crosses the surface. A
/// plotting aid only: the reported times are ReachingCase's.
struct ReachingCurves {
  double s0 = 0.0;
  std::vector<std::array<double, 4>> samples;  // t (s), s of fprl, dprl, pdprl
};

/// One closed-loop run of Section 3.2.1 (no disturbance), every 10 ms recorded.
struct ClosedLoopCase {
  LawKind law = LawKind::pdprl;
  double paper_pendulum = 0.0, paper_cart = 0.0;  // the printed convergence times (s)
  ClosedLoopSpec spec;
  SimulationResult result;
};

/// One run of Section 3.2.2 (d = 0.2 sin t) with one observer form; the PDPRL's recorded.
struct ObserverCase {
  ObserverKind observer = ObserverKind::standard;
  LawKind law = LawKind::pdprl;
  ClosedLoopSpec spec;
  SimulationResult result;
};

/// A reaching law's rate near the surface, against the chattering it produced.
struct ChatteringCase {
  LawKind law = LawKind::pdprl;
  std::array<double, 3> rate{};     // R(0.001), R(0.01), R(0.1)
  double near_zero_gain = 0.0;      // eps1 + eps2 (PDPRL), k2 (FPRL, DPRL)
  double chattering_tv = 0.0;       // TV of u in Section 3.2.1
};

/// gamma1, gamma2, p, phi_s identified on the six printed settling times, and Section
/// 3.2.1 again at the identified values.
struct SurfaceIdentification {
  SettlingIdentificationSettings settings;
  SettlingIdentification result;
  std::vector<double> shipped;                       // the study's values, in result.values order
  std::map<std::string, ClosedLoopMetrics> loop;     // law -> metrics at the identified values
};

/// The three laws each tuned (compare-laws-<law>/tuned.json), held-out means.
struct TunedLaw {
  std::string law, status;
  std::size_t evaluations = 0;
  double tuning_cost = 0.0, heldout_cost = 0.0;
  double settling_x1 = 0.0, settling_x3 = 0.0, chattering_tv = 0.0;  // means
  double max_abs_u = 0.0;                                            // max
};
struct TunedComparison {
  std::filesystem::path missing;   // the first tuned.json not found (empty: all three read)
  std::vector<TunedLaw> laws;      // dprl, fprl, pdprl (by name; empty when one is missing)
};

struct PaperReproduction {
  ReproductionInputs inputs;
  ReachingGains reaching_gains, pendulum_gains;
  double reaching_Ts = 0.0, pendulum_Ts = 0.0;  // s
  std::vector<ReachingCase> fig4;               // law-major: fprl, dprl, pdprl x s0 = 1, 5, 50
  std::vector<ReachingCurves> curves;           // s0 = 1, 5, 50
  std::vector<ClosedLoopCase> section_3_2_1;    // fprl, dprl, pdprl
  std::vector<ObserverCase> section_3_2_2;      // standard then printed, each the study's laws
  double observer_rms = 0.0, printed_observer_rms = 0.0;  // PDPRL, RMS of d - d_hat
  double d_rms = 0.0;                           // RMS of d over the observer's window
  std::vector<ChatteringCase> chattering;
  std::optional<SurfaceIdentification> identification;   // inputs.identify
  std::optional<TunedComparison> tuned_comparison;       // inputs.comparison_results set
  FixedTimeBound bound;                         // of the PDPRL with the reaching study's gains
  ClaimMeasures measures;                       // what the claims judge
  std::vector<Claim> claims;
};

/// Loads the three studies (StudyError for a bad one, before anything runs), runs every
/// case and judges the claims.
PaperReproduction reproduce_paper(const ReproductionInputs& inputs);

}  // namespace smctune
