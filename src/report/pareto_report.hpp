#pragma once
// The outputs of `smctune pareto` (tune/pareto_study.hpp; every field in docs/pareto.md),
// written atomically into the output directory:
//   pareto.json        settings, limits, every run (law, method, hypervolume and its
//                      curve, the front with objectives, margins, held-out values and
//                      all gains), every law's front, the paper's points, dominance
//                      shares, segments and the verdict
//   pareto.csv         one row per front point of every run
//   pareto_paper.csv   the paper's gains of each law (tuning and held-out objectives)
//   hypervolume.csv    law, method, evaluations, hypervolume (the curves)
//   pareto_fronts.dat, hypervolume.dat   plot data (one block per law / run)
//   pareto.gp/.png/.svg       the fronts of the laws with the paper's points
//   hypervolume.gp/.png/.svg  hypervolume against evaluations, one panel per law
// Each run's evaluation log (its checkpoint) is <law>_<method>.log beside them (cli/).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "tune/pareto_study.hpp"

namespace smctune {

nlohmann::json pareto_json(const ParetoResult& result);

/// The verdict as pareto.json's "text": the outcome's sentence, then per other law the
/// hypervolumes and dominated shares, then the all-law front's segments.
std::string pareto_verdict_text(const ParetoVerdict& verdict);

/// Writes the files above into `directory`; returns pareto.json's document.
nlohmann::json write_pareto_result(const std::filesystem::path& directory, const ParetoResult& result);

}  // namespace smctune
