// The C source of `smctune export` (codegen/c_controller.hpp): its literals are exact,
// it states the API and what it measures, its operation counts follow the law, and a
// plant type without a C model is refused. That the code computes the library's
// controller bit for bit is tested by compiling and running it in the loop
// (tests/codegen/export_sil.cmake, ctest export_software_in_the_loop).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "codegen/c_controller.hpp"
#include "sim/plant_registry.hpp"

using namespace smctune;

TEST_CASE("c_literal: hexadecimal literals read back to the same double and float", "[codegen]") {
  for (double v : {0.1, -1.0 / 3.0, 5e-3, 1e300, 4.9e-324, 0.0, 2.0 / 3.0}) {
    std::string text = c_literal(v, CPrecision::double_precision);
    if (text.front() == '(') text = text.substr(1, text.size() - 2);
    CHECK(std::strtod(text.c_str(), nullptr) == v);
    if (std::abs(v) > 3.4e38) {  // beyond FLT_MAX: float's value is infinite, and so is the literal
      CHECK(c_literal(v, CPrecision::single_precision) == "INFINITY");
      continue;
    }
    std::string single = c_literal(v, CPrecision::single_precision);
    if (single.front() == '(') single = single.substr(1, single.size() - 2);
    REQUIRE(single.back() == 'f');
    CHECK(std::strtof(single.c_str(), nullptr) == static_cast<float>(v));
  }
  CHECK(c_literal(std::numeric_limits<double>::infinity(), CPrecision::double_precision) == "INFINITY");
}

TEST_CASE("c_controller_source: the API, SMCTUNE_MEASURED and the operation counts", "[codegen]") {
  CControllerRequest rq;
  rq.Ts = 1e-3;
  rq.provenance = {"Study: unit test"};
  const CControllerSource state = c_controller_source(rq);  // exact velocities: the state is measured
  CHECK(state.measured == 4);
  CHECK(state.header.find("#define SMCTUNE_MEASURED 4") != std::string::npos);
  CHECK(state.header.find("double smctune_controller_step(smctune_controller_state *s, const double y[4]);") !=
        std::string::npos);
  CHECK(state.header.find("Study: unit test") != std::string::npos);
  CHECK(state.source.find("malloc") == std::string::npos);
  // PDPRL: 5 pow over its three pieces, 2 in the surfaces; one sqrt (the observer); sin, cos.
  CHECK(state.pow_calls == 7);
  CHECK(state.sqrt_calls == 1);
  CHECK(state.trig_calls == 2);
  CHECK(state.arithmetic > 40);

  rq.controller.velocity.kind = VelocityEstimate::levant;
  rq.controller.law = LawKind::fprl;
  rq.controller.u_max = 20.0;
  const CControllerSource positions = c_controller_source(rq);
  CHECK(positions.measured == 2);
  CHECK(positions.header.find("#define SMCTUNE_MEASURED 2") != std::string::npos);
  CHECK(positions.pow_calls == 3);   // FPRL's one, the surfaces' two
  CHECK(positions.sqrt_calls == 3);  // the observer's and each differentiator's
  CHECK(positions.source.find("U_MAX") != std::string::npos);
}

TEST_CASE("c_controller_source: a plant type without a C model is refused", "[codegen]") {
  static const std::uint32_t type = [] {
    RegisteredPlant p = registered_plant(0);
    p.name = "codegen_test_plant_without_c_terms";
    p.c_terms.clear();
    return add_plant_type(p);
  }();
  CControllerRequest rq;
  rq.model = default_plant_params(type);
  CHECK_THROWS_WITH(c_controller_source(rq), Catch::Contains("has no C model"));
  rq.model = default_plant_params(0);
  rq.Ts = 0.0;
  CHECK_THROWS_WITH(c_controller_source(rq), Catch::Contains("Ts"));
}
