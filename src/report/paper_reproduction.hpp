#pragma once
// `smctune reproduce`: the paper's figures and numbers regenerated from the shipped
// studies, side by side with the values the paper prints, in one Markdown report with
// its figures (results/reproduce/report.md). Deterministic: no timestamps; the same
// studies give the same bytes.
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
//   claims                  each claim of the paper, reproduced or not by a stated rule on
//                           the numbers above (docs/reports.md), at the top of the report
#include <filesystem>

#include <nlohmann/json.hpp>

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

/// Runs every case, writes report.md, CSVs, gnuplot scripts and figures into out_dir, and
/// returns the numbers as JSON (also written as reproduce.json). Throws StudyError for a
/// bad study (before anything is written).
nlohmann::json write_paper_reproduction(const ReproductionInputs& inputs, const std::filesystem::path& out_dir);

}  // namespace smctune
