// Every element of the rig in the batch backend (sim/batch_kernel.hpp) against the scalar
// path, with the continuous and the discrete controller, at every vector width this CPU
// runs: statuses exactly, objectives within the
// tolerance of docs/batch-backend.md; each lane its own noise stream (a lane's result
// equals the scalar run of its scenario, whatever its neighbours).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "evaluate/evaluator.hpp"
#include "objectives/objective_catalog.hpp"
#include "sim/batch_simulation.hpp"
#include "study/study.hpp"

using namespace smctune;

namespace {

// implementation: the controller's ([controller] implementation, continuous or discrete).
std::string study_with(const std::string& rig, const std::string& implementation) {
  return R"([study]
name = "rig-batch"
[simulation]
horizon = 3.0
[controller]
law = "pdprl"
implementation = ")" + implementation + R"("
[scenarios]
default = "s"
[[scenarios.sets.s]]
x1_deg = [-60.0, -30.0, 30.0, 60.0]
[[scenarios.sets.s]]
m1 = { relative = 0.2 }
[[scenarios.sets.s]]
disturbance = ["study"]
[[disturbance]]
type = "sine"
amplitude = 0.2
omega = 1.0
[rig]
)" + rig;
}

bool agree(const std::string& name, double batch, double scalar, double Ts) {
  const bool chattering = name.starts_with("chattering") || name == "observer_rms_error" ||
                          name.starts_with("steady_state_error");
  const double tol = chattering ? 5e-2 : 1e-4;
  const double diff = std::abs(batch - scalar);
  if (diff <= tol * std::max(std::abs(scalar), 1.0)) return true;
  const bool time = name.starts_with("settling_time") || name.starts_with("rise_time") ||
                    name.find("reaching_time") != std::string::npos;
  return time && diff <= Ts * (1.0 + 1e-9);
}

}  // namespace

TEST_CASE("rig elements: batch = scalar at every width", "[rig][batch]") {
  const std::vector<int> widths = available_batch_widths();
  if (widths.empty()) {
    WARN("no SIMD width on this CPU: the batch backend is not compiled in or not runnable");
    return;
  }
  const std::string rig = GENERATE(as<std::string>{},
      "x1_counts_per_rev = 4096\nx3_resolution = 5e-5\nvelocity = \"filtered_difference\"\n",
      "x1_noise_std = 2e-4\nx3_noise_std = 2e-5\nvelocity = \"difference\"\ndelay_samples = 1\n",
      "x1_counts_per_rev = 8192\nvelocity = \"levant\"\nlevant_L1 = 100.0\nlevant_L3 = 30.0\n",
      "computation_delay = true\nrate_limit = 2000.0\ndead_zone = 0.05\nlag_tau = 0.002\n",
      "viscous_friction = 0.5\ncoulomb_friction = 0.3\nstatic_friction = 0.4\n");
  const std::string implementation = GENERATE(as<std::string>{}, "continuous", "discrete");
  INFO(rig << "implementation " << implementation);
  const Study study = parse_study(study_with(rig, implementation), "rig.toml");
  EvaluationInputs scalar_inputs = evaluation_inputs(study);
  scalar_inputs.backend = {EvaluatorBackend::scalar, 0};
  const Evaluator scalar(scalar_inputs);
  const Evaluation s = scalar.evaluate_baseline(LawKind::pdprl);
  REQUIRE(s.failures == 0);
  const auto catalog = objective_catalog();
  for (int w : widths) {
    INFO("width " << w);
    EvaluationInputs batch_inputs = scalar_inputs;
    batch_inputs.backend = {EvaluatorBackend::batch, w};
    const Evaluator batch(batch_inputs);
    REQUIRE(batch.batch_width() == w);
    const Evaluation b = batch.evaluate_baseline(LawKind::pdprl);
    REQUIRE(b.scenarios.size() == s.scenarios.size());
    for (std::size_t i = 0; i < s.scenarios.size(); ++i) {
      CHECK(b.scenarios[i].status == s.scenarios[i].status);
      for (std::size_t k = 0; k < objective_count; ++k) {
        const std::string name(catalog[k].name);
        INFO("scenario " << i << " " << name << " batch " << b.scenarios[i].values[k] << " scalar "
                         << s.scenarios[i].values[k]);
        CHECK(agree(name, b.scenarios[i].values[k], s.scenarios[i].values[k], 1e-3));
      }
    }
  }
}
