#pragma once
// `smctune pareto STUDY`: the speed-versus-chattering trade-off as a Pareto front. For
// each weight w of the study's [pareto] table the tuner of src/tune/ minimises
//
//   J_w = w * mean(speed) / baseline + (1 - w) * mean(chattering) / baseline
//         + failure term of [objective]
//
// (speed, chattering: objective names of objectives/objective_catalog, by default
// settling_time_x1 and chattering_tv; baseline: the study's own gains), with the study's
// [tune] search space and stages. Each point is written to <out>/w_<i>/ as a full tune
// result; the front (every point, its dominance, the paper's gains as reference) goes to
// pareto.json, pareto.csv and a gnuplot figure. A weighted sum finds the convex part of
// the front only; the points it returns are filtered for dominance on the tuning set.
//
//   [pareto]
//   speed = "settling_time_x1"
//   chattering = "chattering_tv"
//   weights = [0.1, 0.3, 0.5, 0.7, 0.9]    # each in [0, 1]
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "study/study.hpp"
#include "tune/tune_study.hpp"

namespace smctune {

struct ParetoSettings {
  std::string speed = "settling_time_x1";
  std::string chattering = "chattering_tv";
  std::vector<double> weights;
};

/// Parses [pareto]; throws StudyError naming file:line:col, key, rule and value.
ParetoSettings parse_pareto_settings(const toml::table& section, const std::string& origin);
void validate_pareto_section(const toml::table& section, const std::string& origin);

/// Indices of the points no other point dominates (both coordinates minimised; a point
/// dominates another when it is <= in both and < in one). Order of the input kept.
std::vector<std::size_t> non_dominated(const std::vector<std::pair<double, double>>& points);

/// Runs the sweep (see the header comment) and returns pareto.json's document.
nlohmann::json pareto_sweep(const Study& study, const TuneStudyOptions& options);

}  // namespace smctune
