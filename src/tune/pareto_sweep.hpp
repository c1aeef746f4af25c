#pragma once
// `smctune pareto STUDY`: the speed-versus-chattering trade-off as a Pareto front. For
// each weight w of the study's [pareto] settings the tuner of src/tune/ minimises
//
//   J_w = w * mean(speed) / baseline + (1 - w) * mean(chattering) / baseline
//         + failure term of [objective]
//
// (speed, chattering: objective names of objectives/objective_catalog, by default
// settling_time_x1 and chattering_tv; baseline: the study's own gains), with the study's
// [tune] search space and stages. Each point is a full tune result (report/ writes it to
// <out>/w_<i>/); the front (every point, its dominance, the paper's gains as reference)
// is report/pareto_report.hpp's pareto.json, pareto.csv and gnuplot figure. A weighted
// sum finds the convex part of the front only; the points it returns are filtered for
// dominance on the tuning set.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tune/pareto_settings.hpp"
#include "tune/tune_study.hpp"

namespace smctune {

/// What a sweep tunes: the [tune] problem's parts that do not depend on the weight.
struct ParetoProblem {
  std::string study;
  std::uint64_t seed = 1;
  ParetoSettings settings;
  TuneSettings tune;
  ControllerSpec baseline;
  bool study_fixed_time = false;
  EvaluationInputs tuning;                  // its objective's terms are replaced per weight
  std::optional<EvaluationInputs> heldout;
};

struct ParetoPoint {
  double weight = 0.0;
  std::string directory;                    // w_<i>, two digits
  double speed = 0.0;                       // mean over the tuning set
  double chattering = 0.0;
  std::optional<double> heldout_speed, heldout_chattering;
  ControllerSpec gains;                     // the tuned controller
  Termination termination;
  bool non_dominated = false;
};

struct ParetoResult {
  std::string study;
  std::uint64_t seed = 1;
  std::string speed, chattering;            // objective names
  double baseline_speed = 0.0, baseline_chattering = 0.0;  // the study's gains, tuning set
  std::vector<ParetoPoint> points;          // in weight order
};

/// Per weight: opens the point's checkpoint (may return null) before its run, and
/// receives its full tune result after it (report/ writes w_<i>/ there).
struct ParetoHooks {
  std::function<EvaluationCheckpoint*(std::size_t index, double weight, const std::string& directory)> checkpoint;
  std::function<void(std::size_t index, const std::string& directory, const TuneStudyResult& result)> point_done;
};

/// The weighted problem of weight w: the two terms, mean, "baseline" scales, in name order.
EvaluationInputs weighted_inputs(const EvaluationInputs& inputs, const ParetoSettings& settings, double w);

/// Indices of the points no other point dominates (both coordinates minimised; a point
/// dominates another when it is <= in both and < in one). Order of the input kept.
std::vector<std::size_t> non_dominated(const std::vector<std::pair<double, double>>& points);

/// Runs the sweep (see the header comment). Throws StudyError for bad input.
ParetoResult pareto_sweep(const ParetoProblem& problem, const TuneStudyOptions& options, const ParetoHooks& hooks);

}  // namespace smctune
