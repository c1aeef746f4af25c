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
#include <filesystem>

#include <nlohmann/json.hpp>

namespace smctune {

struct ReproductionInputs {
  std::filesystem::path reaching_study;    // studies/paper-reaching.toml
  std::filesystem::path pendulum_study;    // studies/paper-pendulum.toml
  std::filesystem::path disturbed_study;   // studies/paper-pendulum-disturbed.toml
};

/// Runs every case, writes report.md, CSVs, gnuplot scripts and figures into out_dir, and
/// returns the numbers as JSON (also written as reproduce.json). Throws StudyError for a
/// bad study (before anything is written).
nlohmann::json write_paper_reproduction(const ReproductionInputs& inputs, const std::filesystem::path& out_dir);

}  // namespace smctune
