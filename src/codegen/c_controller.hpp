#pragma once
// The discrete controller of a study as C99 source (`smctune export`, docs/export.md): the
// controller an MCU runs, equal operation for operation to the library's discrete
// controller ([controller] implementation = "discrete"; control/controller_implementation.hpp),
// so that in double precision, compiled without contraction of multiply-adds (-std=c99
// does not contract; the library is built with -ffp-contract=off) and run in the
// library's loop (`smctune sil`), it gives the same bits.
//
// Per sample k, step(y) computes, with the model's nominal parameters (form (1)-(4)):
//   positions y -> velocities by the study's estimator (control/velocity_estimator.hpp),
//   first step after reset: observer state from that velocity (d_hat = 0),
//   f1, b1, f2, b2 at the estimated state (the plant type's c_terms),
//   d_hat of the observer (26) (corrected; control/observer.hpp),
//   surfaces (5)-(8), reaching law (13)/(35)/(36), control (29) corrected, clipped to u_max,
//   then the observer's Euler step with f1 + b1 u_k.
// C99 with <math.h> only: no heap, no global mutable state (constants are static const),
// the caller owns the state struct.
#include <string>
#include <vector>

#include "model/plant_params.hpp"
#include "sim/simulation.hpp"

namespace smctune {

enum class CPrecision { double_precision, single_precision };

struct CControllerRequest {
  ControllerSpec controller;        // law, gains, surfaces, z' mode, observer, u_max, estimator
  PlantParams model;                // the nominal plant the controller believes in
  double Ts = 1e-3;                 // sample period (s)
  CPrecision precision = CPrecision::double_precision;
  std::vector<std::string> provenance;  // lines for the header's provenance comment
};

struct CControllerSource {
  std::string header;  // smctune_controller.h
  std::string source;  // smctune_controller.c
  int measured = 4;    // SMCTUNE_MEASURED: 4 (the state) or 2 (the positions x1, x3)
  // Upper bounds over every branch of one step (counted in the generated code): calls of
  // pow, of sqrt, of sin/cos, and floating-point add, subtract, multiply and divide.
  int pow_calls = 0, sqrt_calls = 0, trig_calls = 0, arithmetic = 0;
};

/// SMCTUNE_MEASURED of the controller: 4 (the state) with exact velocities, 2 (the
/// positions x1, x3) with a rig's velocity estimator.
int measured_channels(const ControllerSpec& controller);

/// The C source of `request`. Throws std::invalid_argument when the plant type has no C
/// model (RegisteredPlant::c_terms empty) or Ts is not positive and finite.
CControllerSource c_controller_source(const CControllerRequest& request);

/// "0x1.999999999999ap-4": the exact C99 hexadecimal literal of v (float: of float(v), with
/// an f suffix); INFINITY for +inf.
std::string c_literal(double v, CPrecision precision);

}  // namespace smctune
