// The rule text of a parameter is written once, in its struct's Validate(): a study file's
// (or a --set's) refusal of a controller, simulation, rig or plant value quotes that
// struct's rule. Brute force over every controller parameter and a grid of values: the
// study's check of a value (real_parameter_rule_violation) is refused exactly when
// ControllerSpec::Validate refuses it, with the same text; and parse_study refuses a bad
// [simulation] or [rig] value with SimulationOptions::Validate's text.
#include <catch2/catch.hpp>

#include <string>

#include "sim/controller_parameters.hpp"
#include "sim/plant_registry.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"

using namespace smctune;

TEST_CASE("study rules of the controller parameters are ControllerSpec::Validate's", "[study][rules]") {
  CHECK_FALSE(ControllerSpec{}.Validate());
  for (const std::string_view name : tunable_controller_parameters()) {
    for (double v : {-2.0, -1e-9, 0.0, 1e-9, 0.3, 0.999, 1.0, 1.0 + 1e-9, 1.5, 2.0, 2.5, 100.0}) {
      INFO(name << " = " << v);
      ControllerSpec c;
      controller_parameter(c, name) = v;
      const Validation own = c.Validate();
      const std::optional<std::string> study = real_parameter_rule_violation(name, v);
      REQUIRE(own.has_value() == study.has_value());
      if (own) {
        CHECK(own->key == name);
        CHECK(*study == own->rule);
      }
    }
  }
}

TEST_CASE("study refusals of [simulation] and [rig] values quote the structs' rules", "[study][rules]") {
  const auto refusal = [](const std::string& text) -> std::string {
    try {
      parse_study(text, "r.toml");
    } catch (const StudyError& e) {
      return e.what();
    }
    return "accepted";
  };
  const auto rule_of = [](auto set) {
    SimulationOptions o;
    set(o);
    const Validation v = o.Validate();
    REQUIRE(v);
    return v->rule;
  };
  CHECK_THAT(refusal("[simulation]\nfall_limit = 1.6\n"),
             Catch::Contains("'simulation.fall_limit': rule " + rule_of([](SimulationOptions& o) { o.fall_limit = 1.6; })));
  CHECK_THAT(refusal("[simulation]\nsubsteps = 0\n"),
             Catch::Contains("'simulation.substeps': rule " + rule_of([](SimulationOptions& o) { o.substeps = 0; })));
  CHECK_THAT(refusal("[rig]\ndead_zone = -0.5\n"),
             Catch::Contains("'rig.dead_zone': rule " + rule_of([](SimulationOptions& o) { o.rig.actuation.dead_zone = -0.5; })));
  CHECK_THAT(refusal("[rig]\ndelay_samples = 33\n"),
             Catch::Contains("'rig.delay_samples': rule " +
                             rule_of([](SimulationOptions& o) { o.rig.measurement.delay_samples = 33; })));
  CHECK_THAT(refusal("[simulation]\nu_max = 0.0\n"), Catch::Contains("'simulation.u_max': rule u_max > 0"));
  // The file's own forms keep their texts: the seed, the observer window.
  CHECK_THAT(refusal("[study]\nseed = -1\n"), Catch::Contains("'study.seed': rule seed >= 0, got -1"));
  CHECK_THAT(refusal("[simulation]\nobserver_window_start = -0.5\n"),
             Catch::Contains("'simulation.observer_window_start': rule observer_window_start > -1e-300"));
  // A plant parameter: the registered type's rule (validate_plant_params).
  PlantParams plant;
  plant.values[*registered_plant(plant.type).parameter_index("m1")] = -1.0;
  const Validation own = validate_plant_params(plant);
  REQUIRE(own);
  CHECK_THAT(refusal("[plant]\nm1 = -1.0\n"), Catch::Contains("'plant.m1': rule " + own->rule));
}
