#pragma once
// The outputs of `smctune pareto` (tune/pareto_sweep.hpp), written atomically:
//   pareto.json            study, seed, speed, chattering, baseline {speed, chattering},
//                          points [{weight, directory, speed, chattering, heldout_speed,
//                          heldout_chattering, gains, termination, non_dominated}]
//   pareto.csv             the points sorted by speed (the front draws as a line)
//   pareto_baseline.csv    the paper's gains
//   pareto.gp, pareto.png, pareto.svg   the figure (gnuplot)
// Each point's own tune result lives in <directory>/w_<i>/ (report/tune_report.hpp).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "tune/pareto_sweep.hpp"

namespace smctune {

nlohmann::json pareto_json(const ParetoResult& result);

/// Writes the files above into `directory`; returns pareto.json's document.
nlohmann::json write_pareto_result(const std::filesystem::path& directory, const ParetoResult& result);

}  // namespace smctune
