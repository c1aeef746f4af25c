#pragma once
// What a plant of the class (1)-(4) tells the rest of smctune about itself, and the
// concept a plant type meets (docs/user-plants.md). A plant type is a class template on
// its parameter scalar S, `P<S>`: S = double for one plant, or an xsimd batch whose lanes
// carry their own parameters (the batch backend, sim/batch_kernel.hpp). For P<double>:
//
//   P<double>::parameters     std::array<PlantParameter, N>, N <= max_plant_parameters:
//                             name (a study key in [plant]), unit, default, meaning
//   P<double>::coordinates    std::array<PlantCoordinate, 2>: x1 (the unactuated
//                             coordinate, an angle from upright or from hanging) and x3
//                             (the actuated one), names and units for reports
//   P<double>::input          PlantCoordinate: the input u, its name and unit
//   P<S>(std::array<S, N>)    the plant with these parameter values (in `parameters` order)
//   p.terms(x)                AffineTerms<T> (f1, b1, f2, b2) at state x, a template on the
//                             lane type T (double, or the batch type)
//   P<double>::Validate(v)    Validation (util/rule_violation.hpp) of a parameter vector,
//                             beyond the rules every parameter has (finite; positive where
//                             PlantParameter::positive); nothing when it holds
//
// Optionally p.terms_at(x, sin x1, cos x1) (the closed loop computes sin x1 and cos x1
// once per state and shares them; plants whose terms use other functions of x1 need not
// provide it) and p.energy(x) (tests).
#include <array>
#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>

#include "model/affine_plant.hpp"
#include "util/rule_violation.hpp"

namespace smctune {

/// Most parameters one plant type may have (PlantParams holds them in place).
inline constexpr std::size_t max_plant_parameters = 8;

/// One parameter of a plant type: a key of the study's [plant] section, a scenario
/// axis and a `--set` name.
struct PlantParameter {
  std::string_view name;     // e.g. "m1"
  std::string_view unit;     // e.g. "kg"
  double default_value = 0.0;
  std::string_view meaning;  // one line for docs and reports
  bool positive = true;      // the value must be > 0 (every value must be finite)
};

/// A coordinate (x1 or x3) or the input u: its name in reports ("pendulum", "cart") and unit.
struct PlantCoordinate {
  std::string_view name;
  std::string_view unit;
};

/// The concept of the header comment, checked on P<double>.
template <template <class> class P>
concept PlantType = requires(const P<double>& p, const PlantState<double>& x) {
  { p.terms(x) } -> std::same_as<AffineTerms<double>>;
  { P<double>::parameters.size() } -> std::convertible_to<std::size_t>;
  { P<double>::parameters[0] } -> std::convertible_to<PlantParameter>;
  { P<double>::coordinates[1] } -> std::convertible_to<PlantCoordinate>;
  { P<double>::input } -> std::convertible_to<PlantCoordinate>;
  requires P<double>::parameters.size() >= 1 && P<double>::parameters.size() <= max_plant_parameters;
  requires std::constructible_from<P<double>, std::array<double, P<double>::parameters.size()>>;
  { P<double>::Validate(std::array<double, P<double>::parameters.size()>{}) } -> std::same_as<Validation>;
};

/// The terms of `plant` at x given s = sin x1, c = cos x1: its terms_at where it has one,
/// else its terms(x).
template <class Plant, class T>
[[gnu::always_inline]] inline AffineTerms<T> plant_terms(const Plant& plant, const PlantState<T>& x, const T& s,
                                                         const T& c) {
  if constexpr (requires { plant.terms_at(x, s, c); }) return plant.terms_at(x, s, c);
  else return plant.template terms<T>(x);
}

}  // namespace smctune
