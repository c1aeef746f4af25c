#pragma once
// JSON, CSV and figure outputs of `smctune simulate` (library side, so the CLI stays thin).
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/simulation.hpp"

namespace smctune {

/// {"law", "status", "t_end", "final_state", "metrics": {...}}; observer_rms_error is
/// present only where an observer runs.
nlohmann::json simulation_to_json(const ClosedLoopSpec& spec, const SimulationResult& result);

/// One row per recorded sample: t,x1,x2,x3,x4,u,s1,s2,z,d,d_hat (17 significant digits).
std::string trajectory_csv(const std::vector<Sample>& trajectory);

/// gnuplot script drawing x1, x3, u, s1 (and d, d_hat) for several laws from
/// trajectory_<law>.csv files in the same directory into <stem>.png and <stem>.svg.
std::string trajectory_plot_script(const std::vector<std::string>& laws, const std::string& stem,
                                   const std::string& title, std::string_view x3_unit = "m");

}  // namespace smctune
