#pragma once
// How the controller's own dynamic state advances between two samples (docs/model.md,
// "The controller in discrete time"; study key [controller] implementation):
//
//   continuous  the observer (26) is integrated with the plant by RK4 over the sample
//               period, its inputs held (the paper's continuous-time model; default)
//   discrete    what a microcontroller runs: at sample k, after u_k is computed,
//               y_obs,k+1 = y_obs,k + Ts y_obs'(y_obs,k, x2_hat,k, f1 + b1 u_k), one
//               explicit Euler step; `smctune export` writes exactly this controller
//
// The velocity estimator of a rig (control/velocity_estimator.hpp) is discrete in both.
#include <string_view>

namespace smctune {

enum class ControllerImplementation { continuous, discrete };

std::string_view to_string(ControllerImplementation implementation);

}  // namespace smctune
