#pragma once
// Rotary inverted pendulum (Furuta pendulum): a motor turns an arm of length Lr in the
// horizontal plane; at its tip a pendulum (a uniform thin rod of mass m1, pivot to
// centre of mass L, inertia (4/3) m1 L^2 about the pivot, its inertia about its own axis
// neglected) swings in the plane normal to the arm. Jr: the arm's (and rotor's) inertia
// about the motor axis. Lagrange's equations in (alpha, theta), alpha the pendulum angle
// from upright, theta the arm angle, tau the motor torque (derivation: docs/model.md,
// "Rotary inverted pendulum"):
//
//   Jp alpha'' + a c theta''  = Jp s c theta'^2 + m1 g L s
//   a c alpha'' + M33 theta'' = tau - 2 Jp s c alpha' theta' + a s alpha'^2
//
//   Jp = (4/3) m1 L^2,  a = m1 Lr L,  M33 = Jr + m1 Lr^2 + Jp s^2,  s = sin alpha, c = cos alpha.
//
// In form (1)-(4), with the convention of (33) (the actuated axis reversed and u the
// opposite of the actuator's effort): x1 = alpha, x2 = alpha', x3 = -theta, x4 = -theta',
// u = -tau (N m):
//
//   D  = Jp M33 - a^2 c^2                 > 0 for every state (Jp M33 >= Jp m1 Lr^2 > a^2)
//   h1 = Jp s c x4^2 + m1 g L s
//   h2 = 2 Jp s c x2 x4 + a s x2^2
//   f1 = (M33 h1 - a c h2) / D,   b1 = a c / D      (b1 != 0 for |x1| < pi/2)
//   f2 = (a c h1 - Jp h2) / D,    b2 = Jp / D
//
// Mechanical energy E = 1/2 Jp x2^2 - a c x2 x4 + 1/2 M33 x4^2 + m1 g L c, conserved when
// u = 0, d = 0; dE/dt = u x4 (the motor's power tau theta').
#include <array>
#include <cmath>
#include <string_view>

#include "model/plant_description.hpp"

namespace smctune {

template <class S>
class BasicFurutaPendulum {
 public:
  static constexpr std::array<PlantParameter, 5> parameters{{
      {"g", "m/s^2", 9.8, "gravity"},
      {"L", "m", 0.15, "pendulum: pivot to centre of mass (a uniform rod of length 2 L)"},
      {"m1", "kg", 0.1, "pendulum mass"},
      {"Lr", "m", 0.2, "arm length: motor axis to the pendulum's pivot"},
      {"Jr", "kg m^2", 0.005, "inertia of the arm and the rotor about the motor axis"},
  }};
  static constexpr std::array<PlantCoordinate, 2> coordinates{{{"pendulum", "rad"}, {"arm", "rad"}}};
  static constexpr PlantCoordinate input{"torque", "N m"};  // u = -tau (header comment)
  /// terms_at in C for `smctune export` (docs/export.md), operation for operation (the
  /// constructor's products included).
  static constexpr std::string_view c_terms = R"(  const real Jp = (R(4.0) / R(3.0)) * P_m1 * P_L * P_L;
  const real a = P_m1 * P_Lr * P_L;
  const real m1_g_L = P_m1 * P_g * P_L;
  const real arm_inertia = P_Jr + P_m1 * P_Lr * P_Lr;
  const real ac = a * c;
  const real m33 = arm_inertia + Jp * s * s;
  const real inv_D = R(1.0) / (Jp * m33 - ac * ac);
  const real Jp_s_c = Jp * s * c;
  const real h1 = Jp_s_c * x4 * x4 + m1_g_L * s;
  const real h2 = R(2.0) * Jp_s_c * x2 * x4 + a * s * x2 * x2;
  t->f1 = (m33 * h1 - ac * h2) * inv_D;
  t->b1 = ac * inv_D;
  t->f2 = (ac * h1 - Jp * h2) * inv_D;
  t->b2 = Jp * inv_D;
)";

  /// Parameters in the order of `parameters` (g, L, m1, Lr, Jr).
  explicit BasicFurutaPendulum(const std::array<S, 5>& v = {S(9.8), S(0.15), S(0.1), S(0.2), S(0.005)})
      : g_(v[0]), L_(v[1]), m1_(v[2]), Lr_(v[3]), Jr_(v[4]),
        Jp_((4.0 / 3.0) * m1_ * L_ * L_),
        a_(m1_ * Lr_ * L_),
        m1_g_L_(m1_ * g_ * L_),
        arm_inertia_(Jr_ + m1_ * Lr_ * Lr_) {}
  /// Every positive value is a valid rotary pendulum (D > 0, header comment).
  static Validation Validate(const std::array<double, 5>&) { return std::nullopt; }

  template <class T>
  AffineTerms<T> terms(const PlantState<T>& x) const {
    using std::cos;
    using std::sin;
    return terms_at(x, T(sin(x[0])), T(cos(x[0])));
  }

  /// terms(x) given s = sin x1 and c = cos x1 (the closed loop computes them once).
  template <class T>
  AffineTerms<T> terms_at(const PlantState<T>& x, const T& s, const T& c) const {
    const T ac = a_ * c;
    const T m33 = arm_inertia_ + Jp_ * s * s;
    const T inv_D = 1.0 / (Jp_ * m33 - ac * ac);
    const T Jp_s_c = Jp_ * s * c;
    const T h1 = Jp_s_c * x[3] * x[3] + m1_g_L_ * s;
    const T h2 = 2.0 * Jp_s_c * x[1] * x[3] + a_ * s * x[1] * x[1];
    return {(m33 * h1 - ac * h2) * inv_D, ac * inv_D, (ac * h1 - Jp_ * h2) * inv_D, Jp_ * inv_D};
  }

  /// Mechanical energy (J) in the convention of the header comment.
  double energy(const PlantState<double>& x) const {
    const double s = std::sin(x[0]), c = std::cos(x[0]);
    const double m33 = arm_inertia_ + Jp_ * s * s;
    return 0.5 * Jp_ * x[1] * x[1] - a_ * c * x[1] * x[3] + 0.5 * m33 * x[3] * x[3] + m1_g_L_ * c;
  }

 private:
  S g_, L_, m1_, Lr_, Jr_;
  // Jp = (4/3) m1 L^2 (pendulum about its pivot), a = m1 Lr L, m1 g L, Jr + m1 Lr^2.
  S Jp_, a_, m1_g_L_, arm_inertia_;
};

using FurutaPendulum = BasicFurutaPendulum<double>;

}  // namespace smctune
