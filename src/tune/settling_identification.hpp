#pragma once
// Identification of controller parameters from printed settling times: the values of
// `parameters` (e.g. gamma1, gamma2, p, phi_s, which the paper never gives) that best
// reproduce the settling times a paper prints for several closed-loop cases, by least
// squares
//
//   minimise  r(theta) = sqrt( (1/M) sum_cases [ (T1(theta) - T1*)^2 + (T3(theta) - T3*)^2 ] )
//
// (T1: settling_time_x1 of the pendulum, T3: settling_time_x3 of the cart, s; M = 2 x
// cases), over the box of `parameters`. The settling times are read on the sample grid
// (a last exit from the band at t_n = n Ts), so r is piecewise constant in theta: no
// derivative exists and a gradient method would stall. The search is derivative-free and
// multistart (in coordinates
// scaled to [0, 1], log-scaled where asked): NLopt GN_DIRECT_L over the box and seeded
// random points, the best distinct ones refined by LN_NELDERMEAD; deterministic for a
// given seed.
//
// How well each parameter is determined: (a) the spread of every evaluated point whose r
// is within `consistent_within` s of the best (default 0.05 s: half the 0.1 s the paper
// prints its times to); (b) a profile: for each parameter on `profile_points` values of
// its range, the least r over the other parameters (a local search from the best point).
// A parameter whose profile stays within `consistent_within` of the best over a wide range
// is not determined by these six numbers.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/simulation.hpp"

namespace smctune {

struct IdentifiedParameter {
  std::string name;      // a controller parameter (sim/controller_parameters.hpp)
  double lower = 0.0;
  double upper = 1.0;
  bool log_scale = false;
};

struct SettlingCase {
  std::string label;     // e.g. the law
  ClosedLoopSpec spec;   // the run; the identified parameters are overwritten
  double pendulum = 0.0; // target settling_time_x1 (s)
  double cart = 0.0;     // target settling_time_x3 (s)
};

struct SettlingIdentificationSettings {
  std::vector<IdentifiedParameter> parameters;
  int global_evaluations = 600;    // GN_DIRECT_L over the box (0: none)
  int starts = 24;                 // seeded uniform points besides
  // the best `local_searches` distinct points of both are refined:
  int local_searches = 3;
  int local_evaluations = 200;     // per local search
  int profile_points = 7;          // per parameter; 0: no profile
  int profile_evaluations = 40;    // per profile point
  double consistent_within = 0.05; // s of RMS residual
  std::uint64_t seed = 1;
};

struct SettlingProfilePoint {
  double value = 0.0;
  double residual = 0.0;           // least RMS residual found with the parameter held here (s)
};

struct IdentifiedValue {
  std::string name;
  double value = 0.0;
  double consistent_min = 0.0;     // spread of the consistent points
  double consistent_max = 0.0;
  std::vector<SettlingProfilePoint> profile;
};

struct SettlingCaseResult {
  std::string label;
  SimulationStatus status = SimulationStatus::completed;
  double pendulum = 0.0, cart = 0.0;           // simulated at the identified values (s)
  double pendulum_target = 0.0, cart_target = 0.0;
};

struct SettlingIdentification {
  std::vector<IdentifiedValue> values;         // in settings.parameters order
  double residual = 0.0;                       // RMS over the 2 x cases settling times (s)
  double max_abs_error = 0.0;                  // s
  std::vector<SettlingCaseResult> cases;
  std::size_t evaluations = 0;                 // residual evaluations (each: every case simulated)
  std::size_t consistent_points = 0;           // evaluated points within consistent_within of the best
  std::vector<std::string> local_terminations; // NLopt result of the global stage and of each local search
};

/// The settling times of `c` with the parameters set to `values`; a failed run counts its
/// horizon (never NaN).
SettlingCaseResult simulate_settling_case(const SettlingCase& c, const std::vector<IdentifiedParameter>& parameters,
                                          const std::vector<double>& values);

/// Runs the identification. Throws std::invalid_argument for an empty parameter or case
/// list or a bad range.
SettlingIdentification identify_settling_parameters(const std::vector<SettlingCase>& cases,
                                                    const SettlingIdentificationSettings& settings);

}  // namespace smctune
