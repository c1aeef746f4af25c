#pragma once
// The paper's disturbed closed loop (Section 3.2.2, Figs. 8-10) as a ClosedLoopSpec:
// cart-pendulum (33) with the paper's parameters, DTSMC with z' neglected, the given law,
// the standard super-twisting observer, x(0) = [-60 deg, 0, 0, 0], d = 0.2 sin t, 10 s
// at sample period Ts with one RK4 step per sample. gamma1, gamma2, p, phi_s take the
// SurfaceParams defaults (the values of studies/paper-pendulum.toml). The scenario of
// `smctune bench` and of the tests that compare against the hand-written loop.
#include <numbers>

#include "sim/simulation.hpp"
#include "util/angle_units.hpp"

namespace smctune {

inline ClosedLoopSpec paper_disturbed_scenario(double Ts, LawKind law = LawKind::pdprl) {
  ClosedLoopSpec spec;
  spec.controller.law = law;
  spec.controller.observer = ObserverKind::standard;
  spec.controller.zdot = ZdotMode::neglect;
  spec.x0 = {radians_from_degrees(-60.0), 0.0, 0.0, 0.0};
  DisturbanceTerm sine;
  sine.kind = DisturbanceTerm::Kind::sine;
  sine.amplitude = 0.2;  // rad/s^2
  sine.omega = 1.0;      // rad/s
  spec.disturbance = Disturbance({sine});
  spec.options.Ts = Ts;
  spec.options.substeps = 1;
  spec.options.horizon = 10.0;
  return spec;
}

}  // namespace smctune
