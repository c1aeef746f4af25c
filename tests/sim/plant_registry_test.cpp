// The plant registry (sim/plant_registry.hpp): the built-in types by index and name, a
// program's own type through register_plant<P> (here the cart-pendulum's template under a
// second name, whose batch kernels the library already has) running every path the
// built-in runs with the same numbers, and the refusals of names, parameters and axes.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "evaluate/evaluator.hpp"
#include "model/cart_pendulum.hpp"
#include "report/evaluation_report.hpp"
#include "sim/plant_registry.hpp"
#include "sim/register_plant.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

// The shipped robust study with a short horizon, its plant named `type`.
Study robust_as(const std::string& type) {
  Study study = load_study(std::string(SMCTUNE_SOURCE_DIR) + "/studies/robust-pendulum.toml");
  apply_override(study, "horizon=1.0");
  if (type != "cart_pendulum") {
    const PlantParams given = study.plant;
    apply_override(study, "type=" + type);
    study.plant.values = given.values;  // the same g, L, m1, m2
  }
  return study;
}

std::string fingerprint(const Study& study, EvaluatorBackend backend) {
  EvaluationInputs inputs = evaluation_inputs(study);
  inputs.backend.backend = backend;
  const Evaluator evaluator(inputs);
  std::vector<Evaluation> evaluations;
  for (LawKind law : {LawKind::fprl, LawKind::pdprl})
    evaluations.push_back(evaluator.evaluate(evaluator.baseline_controller(), law));
  return metrics_csv(evaluations);
}

}  // namespace

TEST_CASE("built-in plant types: the paper's cart-pendulum is type 0 and the default", "[plant][registry]") {
  const std::vector<std::string> names = plant_type_names();
  REQUIRE(names.size() >= 3);
  CHECK(names[0] == "cart_pendulum");
  CHECK(names[1] == "overhead_crane");
  CHECK(names[2] == "furuta_pendulum");
  CHECK(PlantParams{} == default_plant_params(0));
  CHECK(plant_parameter(PlantParams{}, "m1") == 0.05);
  const PlantParams furuta = default_plant_params(*find_plant_type("furuta_pendulum"));
  CHECK(plant_parameter(furuta, "Jr") == 0.005);
  CHECK_THROWS_WITH(plant_parameter(PlantParams{}, "Jr"),
                    Contains("plant 'cart_pendulum' has no parameter 'Jr' (its parameters: g, L, m1, m2)"));
  CHECK(registered_plant(2).coordinates[1].name == "arm");
  CHECK(registered_plant(2).coordinates[1].unit == "rad");
}

TEST_CASE("a registered plant type runs every path with the built-in's numbers", "[plant][registry]") {
  const std::uint32_t type = register_plant<BasicCartPendulum>("cart_copy");
  CHECK(find_plant_type("cart_copy") == type);
  CHECK_THROWS_WITH(register_plant<BasicCartPendulum>("cart_copy"), Contains("registered already"));
  const Study original = robust_as("cart_pendulum");
  const Study copy = robust_as("cart_copy");
  REQUIRE(copy.plant.type == type);
  // One run, then the evaluator on both backends (scalar kernel and batch kernels of the type).
  const SimulationResult a = simulate(original.closed_loop(LawKind::pdprl));
  const SimulationResult b = simulate(copy.closed_loop(LawKind::pdprl));
  CHECK(a.status == b.status);
  CHECK(a.metrics.settling_time_x1 == b.metrics.settling_time_x1);
  CHECK(a.metrics.chattering_energy == b.metrics.chattering_energy);
  CHECK(fingerprint(original, EvaluatorBackend::scalar) == fingerprint(copy, EvaluatorBackend::scalar));
  CHECK(fingerprint(original, EvaluatorBackend::batch) == fingerprint(copy, EvaluatorBackend::batch));
}

TEST_CASE("[plant] keys are the type's parameters: refusals name the file, the key and the type's list",
          "[plant][registry][study]") {
  CHECK_THROWS_WITH(parse_study("[plant]\ntype = \"furuta_pendulum\"\nm2 = 1.0\n", "f.toml"),
                    Contains("f.toml:3:6: key 'plant.m2': rule a parameter of plant 'furuta_pendulum' (type, g, L, m1, "
                             "Lr, Jr), got 1"));
  CHECK_THROWS_WITH(parse_study("[plant]\ntype = \"furuta_pendulum\"\nJr = -0.1\n", "f.toml"),
                    Contains("f.toml:3:6: key 'plant.Jr': rule Jr > 0, got -0.1"));
  CHECK_THROWS_WITH(parse_study("[plant]\ntype = \"segway\"\n", "f.toml"), Contains("rule one of {cart_pendulum, overhead_crane, furuta_pendulum"));
  // The type resets the parameters to its defaults, whatever the key order in the file.
  const Study furuta = parse_study("[plant]\nLr = 0.25\ntype = \"furuta_pendulum\"\n", "f.toml");
  CHECK(plant_parameter(furuta.plant, "Lr") == 0.25);
  CHECK(plant_parameter(furuta.plant, "Jr") == 0.005);
  // --set by the parameter's name, or plant.<name>; a name the study's type lacks is unknown.
  Study s = furuta;
  apply_override(s, "Jr=0.007");
  apply_override(s, "plant.L=0.2");
  CHECK(plant_parameter(s.plant, "Jr") == 0.007);
  CHECK(plant_parameter(s.plant, "L") == 0.2);
  Study cart = parse_study("", "f.toml");
  CHECK_THROWS_WITH(apply_override(cart, "Jr=0.007"), Contains("--set Jr=0.007: key 'Jr': rule unknown parameter"));
}

TEST_CASE("a scenario axis over a parameter the study's plant lacks is refused where it is written",
          "[plant][registry][scenarios]") {
  const std::string text =
      "[plant]\ntype = \"furuta_pendulum\"\n"
      "[scenarios]\ndefault = \"s\"\n[[scenarios.sets.s]]\nm2 = [1.0, 2.0]\n";
  CHECK_THROWS_WITH(parse_study(text, "f.toml"),
                    Contains("f.toml:6:6: key 'scenarios.sets.s[0].m2': rule a parameter of the study's plant "
                             "'furuta_pendulum' (g, L, m1, Lr, Jr), got m2"));
  const Study ok = parse_study(
      "[plant]\ntype = \"furuta_pendulum\"\n[scenarios]\ndefault = \"s\"\n[[scenarios.sets.s]]\nJr = {relative = 0.2, points = 3}\n",
      "f.toml");
  const ScenarioSet set = resolve_scenario_set(ok, "s");
  REQUIRE(set.scenarios.size() == 3);
  CHECK(plant_parameter(set.scenarios[0].plant, "Jr") == Approx(0.005 * 0.8));
  CHECK(plant_parameter(set.scenarios[2].plant, "Jr") == Approx(0.005 * 1.2));
}

TEST_CASE("plant types: reserved parameter names, type changes by --set and by extends", "[plant][registry][study]") {
  RegisteredPlant bad = make_registered_plant<BasicCartPendulum>("reserved_names");
  bad.parameters[2].name = "Ts";
  CHECK_THROWS_WITH(add_plant_type(bad), Contains("parameter name 'Ts' is reserved"));
  // --set type= of the study's own type keeps its values; another type starts from its defaults.
  Study s = parse_study("[plant]\nm1 = 0.07\n", "f.toml");
  apply_override(s, "type=cart_pendulum");
  CHECK(plant_parameter(s.plant, "m1") == 0.07);
  apply_override(s, "type=furuta_pendulum");
  CHECK(plant_parameter(s.plant, "m1") == 0.1);
  CHECK_FALSE(s.key_locations.contains("plant.m1"));
  // A derived file of another type does not inherit the base's parameters.
  const auto dir = std::filesystem::temp_directory_path() / "smctune-plant-extends";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "base.toml") << "[plant]\nm2 = 2.0\nL = 0.6\n";
  std::ofstream(dir / "derived.toml") << "[study]\nextends = \"base.toml\"\n[plant]\ntype = \"furuta_pendulum\"\nL = 0.2\n";
  const Study d = load_study(dir / "derived.toml");
  CHECK(registered_plant(d.plant.type).name == "furuta_pendulum");
  CHECK(plant_parameter(d.plant, "L") == 0.2);
  CHECK(plant_parameter(d.plant, "Jr") == 0.005);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a scenario's plant is checked by its type's rules where the axis is written", "[plant][registry][scenarios]") {
  // m1 = 0.05 (1 - 1.5): negative, refused at the factor with the scenario named.
  // (parse_study resolves every set to bound its runs, so the study is refused as it is read.)
  CHECK_THROWS_WITH(parse_study("[scenarios]\ndefault = \"s\"\n[[scenarios.sets.s]]\nm1 = [0.05, -0.01]\n", "f.toml"),
                    Contains("f.toml:4:6: key 'scenarios.sets.s[0].m1': rule m1 > 0, got -0.01 in scenario 1"));
}
