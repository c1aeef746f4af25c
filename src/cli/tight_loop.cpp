// Deliberately plain: one function, scalars in locals, no abstractions. See tight_loop.hpp.
#include "tight_loop.hpp"

#include <cmath>

namespace smctune::bench {

TightLoopResult tight_loop_simulate(const TightLoopParams& p) {
  const double inv_e = 0.36787944117144233;
  const double mt = p.m1 + p.m2;
  double x1 = p.x1_0, x2 = 0, x3 = 0, x4 = 0, xh = 0, w = 0;  // plant + observer (x2_hat, w)
  const long n_samples = std::lround(p.horizon / p.Ts);
  const double h = p.Ts / p.substeps;
  double tv = 0, effort = 0, u_prev = 0;
  long steps = 0;
  for (long n = 0; n <= n_samples; ++n) {
    const double t = n * p.Ts;
    // Plant terms (33).
    double s = std::sin(x1), c = std::cos(x1);
    double den = (4.0 / 3.0) * mt - p.m1 * c * c;
    double f1 = (mt * p.g * s - p.m1 * p.L * s * c * x2 * x2) / (p.L * den);
    double b1 = c / (p.L * den);
    double f2 = (-(4.0 / 3.0) * p.m1 * p.L * x2 * x2 * s + p.m1 * p.g * s * c) / den;
    double b2 = (4.0 / 3.0) / den;
    // Observer estimate.
    double e_obs = x2 - xh;
    double d_hat = p.obs_a * std::copysign(std::sqrt(std::abs(e_obs)), e_obs) + w;
    // Surfaces (5)-(7).
    double ax3 = std::abs(x3);
    double s2 = p.lambda2 * std::copysign(ax3 > 0 ? std::pow(ax3, p.gamma2) : 0.0, x3) + x4;
    double ratio = s2 / p.phi_s;
    double z = std::abs(ratio) < 1 ? p.p * ratio : std::copysign(p.p, ratio);
    double e = x1 - z, ae = std::abs(e);
    double pe = ae > 0 ? std::pow(ae, p.gamma1) : 0.0;
    double s1 = p.lambda1 * std::copysign(pe, e) + x2;
    double cc = ae > 0 ? p.lambda1 * p.gamma1 * pe / ae : 0.0;
    // PDPRL (13).
    double as = std::abs(s1), R;
    if (as >= 1) R = p.k1 * std::pow(as, p.alpha1) + p.k2 * std::pow(as, p.alpha2) + p.k * as;
    else if (as >= inv_e) R = p.eps1 * std::pow(as, p.beta1) + p.eps2 * std::pow(as, p.beta2);
    else if (as > 0) R = (p.eps1 + p.eps2) * std::pow(as, p.beta2);
    else R = 0;
    R = s1 > 0 ? R : -R;
    double u = -(cc * x2 + f1 + d_hat + R) / b1;
    if (n == n_samples) break;  // u_N is never applied
    if (n > 0) tv += std::abs(u - u_prev);
    u_prev = u;
    effort += u * u * p.Ts;
    for (int j = 0; j < p.substeps; ++j) {
      const double tj = t + j * h;
      double k[4][6];
      double y[6] = {x1, x2, x3, x4, xh, w};
      double yt[6];
      for (int stage = 0; stage < 4; ++stage) {
        const double ts = tj + (stage == 0 ? 0.0 : stage == 3 ? h : 0.5 * h);
        if (stage == 0) {
          for (int i = 0; i < 6; ++i) yt[i] = y[i];
        } else {
          const double a = stage == 3 ? h : 0.5 * h;
          for (int i = 0; i < 6; ++i) yt[i] = y[i] + a * k[stage - 1][i];
        }
        if (stage > 0 || j > 0) {
          s = std::sin(yt[0]);
          c = std::cos(yt[0]);
          den = (4.0 / 3.0) * mt - p.m1 * c * c;
          f1 = (mt * p.g * s - p.m1 * p.L * s * c * yt[1] * yt[1]) / (p.L * den);
          b1 = c / (p.L * den);
          f2 = (-(4.0 / 3.0) * p.m1 * p.L * yt[1] * yt[1] * s + p.m1 * p.g * s * c) / den;
          b2 = (4.0 / 3.0) / den;
        }
        const double known = f1 + b1 * u;
        const double eo = yt[1] - yt[4];
        const double dh = p.obs_a * std::copysign(std::sqrt(std::abs(eo)), eo) + yt[5];
        k[stage][0] = yt[1];
        k[stage][1] = known + p.amplitude * std::sin(p.omega * ts);
        k[stage][2] = yt[3];
        k[stage][3] = f2 + b2 * u;
        k[stage][4] = known + dh;
        k[stage][5] = p.obs_b * (eo > 0 ? 1.0 : eo < 0 ? -1.0 : 0.0);
      }
      for (int i = 0; i < 6; ++i) y[i] += (h / 6.0) * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
      x1 = y[0]; x2 = y[1]; x3 = y[2]; x4 = y[3]; xh = y[4]; w = y[5];
      ++steps;
    }
  }
  return {{x1, x2, x3, x4}, tv, effort, steps};
}

}  // namespace smctune::bench
