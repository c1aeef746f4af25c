#include "tune/robustness_curves.hpp"

#include <numbers>

#include "evaluate/evaluator.hpp"
#include "objectives/objective_catalog.hpp"
#include "sim/plant_registry.hpp"
#include "util/angle_units.hpp"

namespace smctune {
namespace {

RobustnessPoint point_on(const EvaluationInputs& inputs, const std::string& axis, double value,
                         const ControllerSpec& tuned, const ControllerSpec& baseline, LawKind law) {
  EvaluationInputs in = inputs;
  in.objective.cost = ObjectiveSpec::default_cost();  // the curves read objectives only: no baseline scales
  const Evaluator evaluator(in);
  RobustnessPoint p{axis, value};
  const Evaluation t = evaluator.evaluate(tuned, law), b = evaluator.evaluate(baseline, law);
  for (int m = 0; m < 4; ++m) {
    const std::size_t k = *find_objective(robustness_metrics[m]);
    p.tuned[m] = t.aggregated[k].mean;
    p.baseline[m] = b.aggregated[k].mean;
  }
  p.tuned_failures = t.failures;
  p.baseline_failures = b.failures;
  return p;
}

}  // namespace

RobustnessCurves robustness_curves(const EvaluationInputs& inputs, const ControllerSpec& tuned,
                                   const ControllerSpec& baseline, LawKind law) {
  RobustnessCurves curves;
  curves.scenario_set = inputs.scenario_set;
  curves.Ts = inputs.base.Ts;
  const RigSettings study_rig = inputs.base.rig;
  const double counts_study = study_rig.measurement.x1.resolution > 0.0
                                  ? 2.0 * std::numbers::pi / study_rig.measurement.x1.resolution
                                  : 4096.0;
  const double x3_at_study = study_rig.measurement.x3.resolution > 0.0 ? study_rig.measurement.x3.resolution : 5e-5;
  for (double n : {512.0, 1024.0, 2048.0, 4096.0, 8192.0, 16384.0}) {
    EvaluationInputs in = inputs;
    in.base.rig.measurement.x1.resolution = 2.0 * std::numbers::pi / n;
    in.base.rig.measurement.x3.resolution = x3_at_study * counts_study / n;
    curves.points.push_back(point_on(in, "encoder", n, tuned, baseline, law));
  }
  // Noise on x3: the same angle where x3 is an angle (an arm, a wheel), else 0.1 m per rad
  // of x1's (a cart, a trolley).
  const bool angular_x3 = registered_plant(inputs.base.plant.type).coordinates[1].unit == "rad";
  for (double deg : {0.0, 0.01, 0.02, 0.05, 0.1}) {
    EvaluationInputs in = inputs;
    const double rad = radians_from_degrees(deg);
    in.base.rig.measurement.x1.noise_std = rad;
    in.base.rig.measurement.x3.noise_std = angular_x3 ? rad : 0.1 * rad;
    curves.points.push_back(point_on(in, "noise", deg, tuned, baseline, law));
  }
  for (int d : {0, 1, 2, 3, 4}) {
    EvaluationInputs in = inputs;
    in.base.rig.measurement.delay_samples = d;
    curves.points.push_back(point_on(in, "delay", d, tuned, baseline, law));
  }
  return curves;
}

}  // namespace smctune
