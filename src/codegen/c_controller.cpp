#include "codegen/c_controller.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <regex>
#include <stdexcept>
#include <string_view>

#include "control/decoupled_terminal_smc.hpp"
#include "control/piecewise_double_power_law.hpp"
#include "sim/plant_registry.hpp"

namespace smctune {
namespace {

// The precision's spelling of the math functions, the literal macro and the real type.
std::string math_prelude(CPrecision precision) {
  if (precision == CPrecision::single_precision)
    return "typedef float real;\n#define R(x) x##f\n#define POW powf\n#define SQRT sqrtf\n#define FABS fabsf\n"
           "#define COPYSIGN copysignf\n#define SIN sinf\n#define COS cosf\n";
  return "typedef double real;\n#define R(x) x\n#define POW pow\n#define SQRT sqrt\n#define FABS fabs\n"
         "#define COPYSIGN copysign\n#define SIN sin\n#define COS cos\n";
}

// pow's exponents are read through a volatile lvalue: a compiler that sees a constant
// exponent replaces pow(a, 2) by a * a and pow(a, -1) by 1 / a (gcc and clang at -O2),
// which are not always pow's correctly rounded result, while the library calls pow.
constexpr const char* exponent_prelude =
    "/* pow's exponent read at run time, so that no compiler turns pow(a, 2) into a * a (not always\n"
    "   pow's result, and the library calls pow): a volatile read of the static const. */\n"
    "#define EXPONENT(e) (*(const volatile real *)&(e))\n";

// One named constant of the generated code, its value in a comment (%.17g) for a reader.
std::string constant(const std::string& name, double v, CPrecision precision, const std::string& meaning) {
  char decimal[64];
  std::snprintf(decimal, sizeof decimal, "%.17g", v);
  return "static const real " + name + " = " + c_literal(v, precision) + ";  /* " + decimal +
         (meaning.empty() ? "" : ", " + meaning) + " */\n";
}

// The velocity estimator of one channel (c: "1" or "3"), control/velocity_estimator.hpp,
// as statements updating s->... and setting `v<c>` from the position `x<c>`.
std::string estimator_code(const VelocityEstimatorSettings& v, const std::string& ch) {
  const std::string y = "x" + ch, prev = "s->y" + ch + "_prev", est = "s->v" + ch;
  switch (v.kind) {
    case VelocityEstimate::exact: return "";
    case VelocityEstimate::difference:
      return "  " + est + " = (" + y + " - " + prev + ") * INV_TS;\n  " + prev + " = " + y + ";\n";
    case VelocityEstimate::filtered_difference:
      return "  " + est + " = " + est + " + FILTER_A * ((" + y + " - " + prev + ") * INV_TS - " + est + ");\n  " + prev +
             " = " + y + ";\n";
    case VelocityEstimate::levant: {
      const std::string z0 = "s->z0_" + ch, z1 = "s->z1_" + ch;
      return "  {\n    const real e = " + z0 + " - " + y + ";\n    " + z0 + " = " + z0 + " + TS * (LEVANT_MINUS_K0_" + ch +
             " * COPYSIGN(SQRT(FABS(e)), e) + " + z1 + ");\n    " + z1 + " = " + z1 + " - TS * LEVANT_K1_" + ch +
             " * sign_of(e);\n    " + est + " = " + z1 + ";\n  }\n";
    }
  }
  return "";
}

std::string law_code(const ControllerSpec& c) {
  std::string out = "/* Reaching law R(s), s' = -R(s): ";
  switch (c.law) {
    case LawKind::fprl:
      out += "FPRL (35), R = k s + k2 |s|^r1 sgn s. */\nstatic real reaching_rate(real s) {\n"
             "  return K * s + K2 * with_sign_of(s, POW(FABS(s), R1));\n}\n";
      break;
    case LawKind::dprl:
      out += "DPRL (36), R = (k1 |s|^r + k2 |s|^r1) sgn s. */\nstatic real reaching_rate(real s) {\n"
             "  const real a = FABS(s);\n  return with_sign_of(s, K1 * POW(a, RR) + K2 * POW(a, R1));\n}\n";
      break;
    case LawKind::pdprl:
      out += "PDPRL (13)/(37), three pieces in |s| (1, 1/e). */\nstatic real reaching_rate(real s) {\n"
             "  const real a = FABS(s);\n  real magnitude = R(0.0);\n"
             "  if (a >= R(1.0)) magnitude = K1 * POW(a, ALPHA1) + K2 * POW(a, ALPHA2) + K * a;\n"
             "  else if (a >= INV_E) magnitude = EPS1 * POW(a, BETA1) + EPS2 * POW(a, BETA2);\n"
             "  else if (a > R(0.0)) magnitude = (EPS1 + EPS2) * POW(a, BETA2);\n"
             "  return with_sign_of(s, magnitude);\n}\n";
      break;
  }
  return out;
}

std::string law_constants(const ControllerSpec& c, CPrecision pr) {
  const ReachingGains& g = c.gains;
  switch (c.law) {
    case LawKind::fprl: return constant("K", g.k, pr, "k") + constant("K2", g.k2, pr, "k2") + constant("R1", g.r1, pr, "r1");
    case LawKind::dprl:
      return constant("K1", g.k1, pr, "k1") + constant("K2", g.k2, pr, "k2") + constant("RR", g.r, pr, "r") +
             constant("R1", g.r1, pr, "r1");
    case LawKind::pdprl: break;
  }
  return constant("K", g.k, pr, "k") + constant("K1", g.k1, pr, "k1") + constant("K2", g.k2, pr, "k2") +
         constant("EPS1", g.eps1, pr, "eps1 = k3") + constant("EPS2", g.eps2, pr, "eps2 = k4") +
         constant("ALPHA1", g.alpha1, pr, "alpha1") + constant("ALPHA2", g.alpha2, pr, "alpha2") +
         constant("BETA1", g.beta1, pr, "beta1") + constant("BETA2", g.beta2, pr, "beta2") +
         constant("INV_E", 1.0 / std::numbers::e, pr, "1/e, where k3, k4 switch");
}

// The observer (26), corrected or printed: the state members, the estimate and the Euler
// step (control/observer.hpp), written with the same operations.
struct ObserverCode {
  std::string members, start, estimate, step;
};

ObserverCode observer_code(ObserverKind kind) {
  switch (kind) {
    case ObserverKind::none: return {"", "", "  const real d_hat = R(0.0);\n", ""};
    case ObserverKind::printed:
      return {"  smctune_real x2_hat, d_hat, eps;  /* printed observer (26): x2 estimate, d estimate, integrator */\n",
              "    s->x2_hat = x2;\n    s->d_hat = R(0.0);\n    s->eps = R(0.0);\n",
              "  const real e_obs = x2 - s->x2_hat;\n  const real d_hat = s->d_hat;\n",
              "  {\n    const real x2_hat = s->x2_hat + TS * (known + s->d_hat);\n"
              "    const real next_d_hat = s->d_hat + TS * (OBS_A * COPYSIGN(SQRT(FABS(e_obs)), e_obs) - s->eps);\n"
              "    s->eps = s->eps + TS * (-OBS_B * sign_of(e_obs));\n    s->x2_hat = x2_hat;\n    s->d_hat = next_d_hat;\n  }\n"};
    case ObserverKind::standard: break;
  }
  return {"  smctune_real x2_hat, w;  /* super-twisting observer: x2 estimate (rad/s), integral term */\n",
          "    s->x2_hat = x2;\n    s->w = R(0.0);\n",
          "  const real e_obs = x2 - s->x2_hat;\n  const real d_hat = OBS_A * COPYSIGN(SQRT(FABS(e_obs)), e_obs) + s->w;\n",
          "  s->x2_hat = s->x2_hat + TS * (known + d_hat);\n  s->w = s->w + TS * (OBS_B * sign_of(e_obs));\n"};
}

int count(const std::string& text, const std::regex& pattern) {
  return static_cast<int>(std::distance(std::sregex_iterator(text.begin(), text.end(), pattern), std::sregex_iterator()));
}

}  // namespace

int measured_channels(const ControllerSpec& controller) {
  return controller.velocity.kind == VelocityEstimate::exact ? 4 : 2;
}

std::string c_literal(double v, CPrecision precision) {
  if (std::isinf(v)) return v > 0 ? "INFINITY" : "(-INFINITY)";
  char text[64];
  if (precision == CPrecision::single_precision) {
    const float f = static_cast<float>(v);
    if (std::isinf(f)) return f > 0 ? "INFINITY" : "(-INFINITY)";  // beyond FLT_MAX: float's limit is none
    std::snprintf(text, sizeof text, "%af", static_cast<double>(f));
  } else {
    std::snprintf(text, sizeof text, "%a", v);
  }
  std::string s = text;
  return s[0] == '-' ? "(" + s + ")" : s;
}

namespace {

// What the controller's settings decide about the code's shape, derived once.
struct CodeShape {
  bool positions_only;    // a rig's estimator: y holds positions, velocities estimated (SMCTUNE_MEASURED 2)
  bool levant;            // that estimator is Levant's differentiator
  bool exact_zdot;        // z' exact: q, g2 and the singularity test
  bool observer;          // an observer (none: d_hat = 0)
  const char* real_name;  // "double" or "float"
};

CodeShape shape_of(const ControllerSpec& c, CPrecision precision) {
  return {measured_channels(c) == 2, c.velocity.kind == VelocityEstimate::levant, c.zdot == ZdotMode::exact,
          c.observer != ObserverKind::none, precision == CPrecision::single_precision ? "float" : "double"};
}

// The header's comment: what the controller is, its provenance, the plant's coordinates,
// the step's equations with the paper's numbers, the saturation, the units, the use.
std::string header_comment(const CControllerRequest& rq, const RegisteredPlant& plant) {
  const ControllerSpec& c = rq.controller;
  const VelocityEstimatorSettings& ve = c.velocity;
  const CodeShape k = shape_of(c, rq.precision);
  std::string h = "/* smctune_controller.h: the decoupled terminal sliding-mode controller (DTSMC) of\n"
                  " * \"A decoupled terminal sliding mode control with a piecewise double power reaching law and\n"
                  " * a super-twisting disturbance observer\" for a fourth-order underactuated system, as tuned by\n"
                  " * smctune and written by `smctune export` (docs/export.md). C99, <math.h> only, no heap, no\n"
                  " * global mutable state; the caller owns smctune_controller_state.\n *\n";
  for (const std::string& line : rq.provenance) h += " * " + line + "\n";
  const auto str = [](std::string_view v) { return std::string(v); };
  h += " *\n * Plant `" + plant.name + "`: x1 = " + str(plant.coordinates[0].name) + " (" + str(plant.coordinates[0].unit) +
       "), x3 = " + str(plant.coordinates[1].name) + " (" + str(plant.coordinates[1].unit) + "), u = " + str(plant.input.name) +
       " (" + str(plant.input.unit) + ") in the model's sign convention (docs/model.md).\n";
  h += " * Law " + std::string(to_string(c.law)) + ", z' " + std::string(to_string(c.zdot)) + ", observer " +
       std::string(to_string(c.observer)) + ", velocities " + std::string(to_string(ve.kind)) + ", arithmetic in " +
       k.real_name + ".\n *\n";
  // The equations of one step, with the paper's numbers (docs/model.md, docs/corrections.md).
  const char* law_text = c.law == LawKind::fprl   ? "FPRL (35): R = k s + k2 |s|^r1 sgn s"
                         : c.law == LawKind::dprl ? "DPRL (36): R = (k1 |s|^r + k2 |s|^r1) sgn s"
                                                  : "PDPRL (13)/(37): three pieces in |s|, switching at 1 and 1/e";
  h += " * One step (the paper's equation numbers):\n";
  if (k.positions_only)
    h += " *   x2, x4 from the measured x1, x3 by the " + std::string(to_string(ve.kind)) + " estimator\n";
  h += " *   f1, b1, f2, b2 of the nominal model at (x1..x4), form (1)-(4)\n"
       " *   s2 = lambda2 |x3|^gamma2 sgn x3 + x4 (6); z = p sat(s2 / phi_s) (7)-(8);\n"
       " *   s1 = lambda1 |x1 - z|^gamma1 sgn(x1 - z) + x2 (5)\n";
  h += std::string(" *   reaching law ") + law_text + "\n";
  if (k.observer)
    h += std::string(" *   d_hat: the ") + (c.observer == ObserverKind::printed ? "printed" : "corrected") +
         " super-twisting observer (26), one explicit Euler step per sample\n";
  h += k.exact_zdot ? " *   u = -[c x2 - c q g2 + f1 + d_hat + R(s1)] / (b1 - c q b2), (29) with its sign corrected, z' exact\n"
                  : " *   u = -[c x2 + f1 + d_hat + R(s1)] / b1, (29) with its sign corrected, z' neglected\n";
  h += " *   c = lambda1 gamma1 |x1 - z|^(gamma1 - 1)\n";
  char saturation[160];
  if (std::isfinite(c.u_max))
    std::snprintf(saturation, sizeof saturation, " *   saturation: u clipped to [-%.17g, %.17g] %s\n", c.u_max, c.u_max,
                  std::string(plant.input.unit).c_str());
  else
    std::snprintf(saturation, sizeof saturation, " *   saturation: none (the study sets no u_max)\n");
  h += saturation;
  h += " * Units: x1 " + str(plant.coordinates[0].unit) + ", x2 " + str(plant.coordinates[0].unit) + "/s, x3 " +
       str(plant.coordinates[1].unit) + ", x4 " + str(plant.coordinates[1].unit) + "/s, u " + str(plant.input.unit) +
       ", time s.\n *\n";
  h += " * Use: at t = 0 call smctune_controller_reset(&s, y0) with the first measurement, then at every\n"
       " * sample k (period SMCTUNE_TS) u = smctune_controller_step(&s, y) with that sample's measurement y\n"
       " * (y0 again at k = 0), and apply u until the next sample. The output is clipped to [-u_max, u_max]\n"
       " * when the study has an actuator limit, and 0 when the exact z' loop is singular.\n";
  return h;
}

// The header's declarations: the macros, the state struct, the functions.
std::string header_declarations(const CControllerRequest& rq, const ObserverCode& obs) {
  const CodeShape k = shape_of(rq.controller, rq.precision);
  std::string h = " */\n#ifndef SMCTUNE_CONTROLLER_H\n#define SMCTUNE_CONTROLLER_H\n\n";
  char ts_text[128];
  std::snprintf(ts_text, sizeof ts_text, "#define SMCTUNE_TS %s /* sample period, s (%.17g) */\n", c_literal(rq.Ts, CPrecision::double_precision).c_str(), rq.Ts);
  h += ts_text;
  h += k.positions_only ? "#define SMCTUNE_MEASURED 2 /* y[0] = x1, y[1] = x3: measured positions; velocities estimated */\n"
                      : "#define SMCTUNE_MEASURED 4 /* y = x1, x2, x3, x4: the measured state */\n";
  h += std::string("\ntypedef ") + k.real_name + " smctune_real;\n\ntypedef struct {\n  int started;  /* 0 until the first step after a reset */\n";
  if (k.positions_only) {
    if (k.levant)
      h += "  smctune_real z0_1, z1_1, z0_3, z1_3;  /* Levant differentiators of x1, x3 */\n";
    else
      h += "  smctune_real y1_prev, y3_prev;  /* previous positions */\n";
    h += "  smctune_real v1, v3;  /* velocity estimates of x1, x3 */\n";
  }
  h += obs.members;
  h += "} smctune_controller_state;\n\n"
       "/* Starts a run: y0 the first measurement (SMCTUNE_MEASURED values). */\n"
       "void smctune_controller_reset(smctune_controller_state *s, const double y0[4]);\n"
       "/* The command (units of u) for the sample's measurement y, held until the next sample. */\n"
       "double smctune_controller_step(smctune_controller_state *s, const double y[4]);\n"
       "/* sizeof(smctune_controller_state), for a caller that allocates the state itself. */\n"
       "unsigned smctune_controller_state_bytes(void);\n"
       "/* SMCTUNE_MEASURED and SMCTUNE_TS, for a caller that loads the code as a shared object. */\n"
       "int smctune_controller_measured(void);\ndouble smctune_controller_ts(void);\n\n#endif\n";
  return h;
}

// Every constant of the source: sample period and estimator factors, the model's
// parameters, the surfaces', law's and observer's gains, the tolerance and the limit.
std::string constants_text(const CControllerRequest& rq, const RegisteredPlant& plant) {
  const ControllerSpec& c = rq.controller;
  const CPrecision pr = rq.precision;
  const VelocityEstimatorSettings& ve = c.velocity;
  const CodeShape k = shape_of(c, pr);
  std::string src = "/* Sample period and the estimator's factors. */\n";
  if (k.observer || k.levant) src += constant("TS", rq.Ts, pr, "Ts, s");
  if (k.positions_only) {
    if (!k.levant) src += constant("INV_TS", 1.0 / rq.Ts, pr, "1/Ts, 1/s");
    if (ve.kind == VelocityEstimate::filtered_difference)
      src += constant("FILTER_A", rq.Ts / (ve.tau + rq.Ts), pr, "Ts/(tau + Ts), the low-pass factor");
    if (k.levant) {
      src += constant("LEVANT_MINUS_K0_1", -(ve.levant_lambda0 * std::sqrt(ve.levant_L1)), pr, "-lambda0 L1^(1/2)");
      src += constant("LEVANT_K1_1", ve.levant_lambda1 * ve.levant_L1, pr, "lambda1 L1");
      src += constant("LEVANT_MINUS_K0_3", -(ve.levant_lambda0 * std::sqrt(ve.levant_L3)), pr, "-lambda0 L3^(1/2)");
      src += constant("LEVANT_K1_3", ve.levant_lambda1 * ve.levant_L3, pr, "lambda1 L3");
    }
  }
  src += "\n/* The model's nominal parameters. */\n";
  for (std::size_t i = 0; i < plant.parameters.size(); ++i)
    src += constant("P_" + std::string(plant.parameters[i].name), rq.model.values[i], pr,
                    std::string(plant.parameters[i].unit) + ", " + std::string(plant.parameters[i].meaning));
  src += "\n/* Surfaces (5)-(8). */\n";
  src += constant("LAMBDA1", c.surfaces.lambda1, pr, "lambda1") + constant("LAMBDA2", c.surfaces.lambda2, pr, "lambda2") +
         constant("GAMMA1", c.surfaces.gamma1, pr, "gamma1") + constant("GAMMA2", c.surfaces.gamma2, pr, "gamma2") +
         constant("SURFACE_P", c.surfaces.p, pr, "p, amplitude of z (rad)") +
         constant("PHI_S", c.surfaces.phi_s, pr, "phi_s, boundary layer of s2");
  src += "\n/* Reaching law. */\n" + law_constants(c, pr);
  if (k.observer)
    src += "\n/* Observer (26). */\n" + constant("OBS_A", c.observer_gains.obs_a, pr, "a") +
           constant("OBS_B", c.observer_gains.obs_b, pr, "b");
  if (k.exact_zdot) src += constant("SINGULAR_TOL", DecoupledTerminalSmc<PiecewiseDoublePowerLaw, ZdotMode::exact>::singular_tolerance, pr, "the exact loop's singularity tolerance");
  if (std::isfinite(c.u_max)) src += constant("U_MAX", c.u_max, pr, "actuator limit, units of u");
  return src;
}

// The sign helpers each step needs and the plant type's terms as a C function (x_i
// declared only where its text uses them: no unused variable).
std::string helpers_and_terms_text(const ControllerSpec& c, const RegisteredPlant& plant) {
  const CodeShape k = shape_of(c, CPrecision::double_precision);
  std::string src = "\ntypedef struct {\n  real f1, b1, f2, b2;\n} terms;\n\n";
  if (k.observer || k.levant)
    src += "static real sign_of(real v) { return v > R(0.0) ? R(1.0) : (v < R(0.0) ? R(-1.0) : R(0.0)); }\n";
  src += "static real with_sign_of(real s, real magnitude) {\n"
         "  return s > R(0.0) ? magnitude : (s < R(0.0) ? -magnitude : R(0.0));\n}\n\n";
  // The plant type's terms: x_i declared only where its text uses them (no unused variable).
  std::string terms_body(plant.c_terms);
  src += "/* Form (1)-(4) of the model: x1' = x2, x2' = f1 + b1 u, x3' = x4, x4' = f2 + b2 u (s = sin x1, c = cos x1). */\n"
         "static void model_terms(const real x[4], real s, real c, terms *t) {\n";
  bool uses_state = false;
  for (int i = 1; i <= 4; ++i) {
    const std::string name = "x" + std::to_string(i);
    if (std::regex_search(terms_body, std::regex("\\b" + name + "\\b"))) {
      src += "  const real " + name + " = x[" + std::to_string(i - 1) + "];\n";
      uses_state = true;
    }
  }
  if (!uses_state) src += "  (void)x;\n";
  if (!std::regex_search(terms_body, std::regex("\\bs\\b"))) src += "  (void)s;\n";
  if (!std::regex_search(terms_body, std::regex("\\bc\\b"))) src += "  (void)c;\n";
  src += terms_body + "}\n\n" + law_code(c) + "\n";
  return src;
}

// reset() and the three accessors.
std::string reset_text(const CodeShape& k) {
  std::string src = "void smctune_controller_reset(smctune_controller_state *s, const double y0[4]) {\n  s->started = 0;\n";
  if (k.positions_only) {
    if (k.levant)
      src += "  s->z0_1 = (real)y0[0];\n  s->z1_1 = R(0.0);\n  s->z0_3 = (real)y0[1];\n  s->z1_3 = R(0.0);\n";
    else
      src += "  s->y1_prev = (real)y0[0];\n  s->y3_prev = (real)y0[1];\n";
    src += "  s->v1 = R(0.0);\n  s->v3 = R(0.0);\n";
  } else {
    src += "  (void)y0;\n";
  }
  src += "}\n\nunsigned smctune_controller_state_bytes(void) { return (unsigned)sizeof(smctune_controller_state); }\n"
         "int smctune_controller_measured(void) { return SMCTUNE_MEASURED; }\n"
         "double smctune_controller_ts(void) { return SMCTUNE_TS; }\n\n";
  return src;
}

// step(): estimator, terms, observer estimate, surfaces, law, control, observer update.
std::string step_text(const ControllerSpec& c, const ObserverCode& obs) {
  const VelocityEstimatorSettings& ve = c.velocity;
  const CodeShape k = shape_of(c, CPrecision::double_precision);
  std::string step = "double smctune_controller_step(smctune_controller_state *s, const double y[4]) {\n";
  if (k.positions_only) {
    step += "  /* Velocities from the measured positions (" + std::string(to_string(ve.kind)) + "). */\n";
    step += "  const real x1 = (real)y[0];\n  const real x3 = (real)y[1];\n";
    step += estimator_code(ve, "1") + estimator_code(ve, "3");
    step += "  const real x2 = s->v1;\n  const real x4 = s->v3;\n";
  } else {
    step += "  const real x1 = (real)y[0];\n  const real x2 = (real)y[1];\n  const real x3 = (real)y[2];\n  const real x4 = (real)y[3];\n";
  }
  step += "  const real x[4] = {x1, x2, x3, x4};\n  terms t;\n";
  if (k.observer) step += "  if (!s->started) { /* the observer starts at the first estimate, d_hat = 0 */\n" + obs.start + "  }\n";
  step += "  s->started = 1;\n  model_terms(x, SIN(x1), COS(x1), &t);\n";
  step += "  /* Observer estimate of the lumped disturbance d of (25). */\n" + obs.estimate;
  step += "  /* Surfaces (5)-(8) and the factors of the control: c = ds1/dx1, q = dz/ds2. */\n"
          "  const real ax3 = FABS(x3);\n"
          "  const real pow_x3 = ax3 > R(0.0) ? POW(ax3, GAMMA2) : R(0.0);\n"
          "  const real s2 = LAMBDA2 * COPYSIGN(pow_x3, x3) + x4;\n"
          "  const real ratio = s2 / PHI_S;\n"
          "  const int in_layer = FABS(ratio) < R(1.0);\n"
          "  const real z = in_layer ? SURFACE_P * ratio : COPYSIGN(SURFACE_P, ratio);\n"
          "  const real e = x1 - z;\n"
          "  const real ae = FABS(e);\n"
          "  const real pow_e = ae > R(0.0) ? POW(ae, GAMMA1) : R(0.0);\n"
          "  const real s1 = LAMBDA1 * COPYSIGN(pow_e, e) + x2;\n"
          "  const real cf = ae > R(0.0) ? LAMBDA1 * GAMMA1 * (pow_e / ae) : R(0.0);\n";
  step += "  /* Control (29), corrected sign: u = -[c x2 + f1 + d_hat + R(s1)] / b1";
  step += k.exact_zdot ? ", z' exact: -[... - c q g2] / (b1 - c q b2). */\n" : " (z' neglected). */\n";
  step += "  real numerator = cf * x2 + t.f1 + d_hat + reaching_rate(s1);\n  real denominator = t.b1;\n  int singular = 0;\n";
  if (k.exact_zdot)
    step += "  {\n    const real q = in_layer ? SURFACE_P / PHI_S : R(0.0);\n"
            "    const real pow_x3_m1 = ax3 > R(0.0) ? pow_x3 / ax3 : R(0.0);\n"
            "    const real g2 = LAMBDA2 * GAMMA2 * pow_x3_m1 * x4 + t.f2;\n"
            "    const real cq = cf * q;\n    numerator = numerator - cq * g2;\n    denominator = denominator - cq * t.b2;\n"
            "    singular = !(denominator * t.b1 >= SINGULAR_TOL * t.b1 * t.b1);\n  }\n";
  step += "  real u = -numerator / denominator;\n";
  if (std::isfinite(c.u_max)) step += "  u = u < -U_MAX ? -U_MAX : (U_MAX < u ? U_MAX : u);\n";
  step += "  if (singular) u = R(0.0);\n";
  if (k.observer)
    step += "  /* The observer's Euler step over the period, with the known part f1 + b1 u of x2'. */\n"
            "  const real known = t.f1 + t.b1 * u;\n" + obs.step;
  step += "  return (double)u;\n}\n";
  return step;
}

// Operation counts over every branch of one step (an upper bound): the step, the law,
// the terms. Binary + - * / outside comments; x[i] and -> are not arithmetic.
void count_operations(std::string code, CControllerSource& out) {
  code = std::regex_replace(code, std::regex("/\\*[^*]*\\*+([^/*][^*]*\\*+)*/"), "");
  code = std::regex_replace(code, std::regex("->"), ".");
  out.pow_calls = count(code, std::regex("\\bPOW\\("));
  out.sqrt_calls = count(code, std::regex("\\bSQRT\\("));
  out.trig_calls = count(code, std::regex("\\b(SIN|COS)\\("));
  out.arithmetic = count(code, std::regex("[A-Za-z0-9_)\\]] [-+*/] "));
}

}  // namespace

CControllerSource c_controller_source(const CControllerRequest& rq) {
  const RegisteredPlant& plant = registered_plant(rq.model.type);
  if (plant.c_terms.empty())
    throw std::invalid_argument("plant type '" + plant.name +
                                "' has no C model (a static c_terms member of the plant type; docs/export.md)");
  if (!(rq.Ts > 0.0) || !std::isfinite(rq.Ts)) throw std::invalid_argument("Ts: expected a positive sample period");
  const ControllerSpec& c = rq.controller;
  const ObserverCode obs = observer_code(c.observer);
  CControllerSource out;
  out.measured = measured_channels(c);
  const std::string step = step_text(c, obs);
  count_operations(step + law_code(c) + std::string(plant.c_terms), out);
  out.header = header_comment(rq, plant) + header_declarations(rq, obs);
  const std::string src = "/* smctune_controller.c: see smctune_controller.h. Generated; edit the study, not this file. */\n"
                          "#include <math.h>\n\n#include \"smctune_controller.h\"\n\n" +
                          math_prelude(rq.precision) + exponent_prelude + "\n" + constants_text(rq, plant) +
                          helpers_and_terms_text(c, plant) + reset_text(shape_of(c, rq.precision)) + step +
                          "\n/* One step, over every branch (an upper bound): " + std::to_string(out.pow_calls) + " pow, " +
                          std::to_string(out.sqrt_calls) + " sqrt, " + std::to_string(out.trig_calls) + " sin/cos, " +
                          std::to_string(out.arithmetic) + " add, subtract, multiply or divide. */\n";
  // Every POW(x, CONSTANT) reads its exponent at run time (exponent_prelude).
  out.source = std::regex_replace(src, std::regex("POW\\(([^,]+), ([A-Z][A-Z0-9_]*)\\)"), "POW($1, EXPONENT($2))");
  return out;
}

}  // namespace smctune
