#pragma once
// The outputs of `smctune fit` (fit/reaching_fit_study.hpp): fit.json's document, the
// reaching-time CSVs and the gnuplot script of the figure. Outputs carry no NaN: every
// quantity that may not exist is JSON null.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "fit/reaching_fit_study.hpp"

namespace smctune {

nlohmann::json to_json(const ReachingFitReport& report);

/// The surrogate of `structure` back from a fit.json document (to_json's layout), e.g.
/// for tune's `reach_time_max` constraint; nullopt when the document has none usable.
std::optional<SurrogateModel> surrogate_from_fit_json(const nlohmann::json& fit_json, SurrogateStructure structure);

/// "# s0,exact,model,staged_bound" rows on the grid (model empty where invalid, staged
/// bound empty but for the PDPRL), 17 significant digits.
std::string reaching_time_csv(const LawFit& fit);
/// "# s0,simulated" rows.
std::string simulated_reaching_time_csv(const LawFit& fit);
/// File names the script reads: reaching_time_<law>.csv, reaching_time_<law>_simulated.csv.
std::string reaching_time_csv_name(const LawFit& fit, bool simulated);

/// gnuplot script drawing <stem>.png and <stem>.svg: exact curves, rk4 points, fitted
/// models and analytic bounds of every law, log-log axes.
std::string reaching_time_plot_script(const ReachingFitReport& report, const std::string& stem);

}  // namespace smctune
