#include "sim/disturbance.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "util/seed_mixing.hpp"

namespace smctune {

Validation DisturbanceTerm::Validate() const {
  const auto text = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  const auto finite = [&](const char* key, double v) -> Validation {
    if (std::isfinite(v)) return std::nullopt;
    return RuleViolation{key, std::string(key) + " finite", text(v)};
  };
  for (const auto& [key, v] : {std::pair{"value", value}, std::pair{"t_step", t_step}, std::pair{"amplitude", amplitude},
                               std::pair{"omega", omega}, std::pair{"phase", phase}, std::pair{"rms", rms},
                               std::pair{"omega_c", omega_c}})
    if (auto broken = finite(key, v)) return broken;
  if (rms < 0.0) return RuleViolation{"rms", "rms >= 0", text(rms)};
  if (!(omega_c > 0.0)) return RuleViolation{"omega_c", "omega_c > 0", text(omega_c)};
  if (components < 1 || components > 100000)
    return RuleViolation{"components", "1 <= components <= 100000", std::to_string(components)};
  return std::nullopt;
}

std::string to_string(DisturbanceTerm::Kind kind) {
  switch (kind) {
    case DisturbanceTerm::Kind::constant: return "constant";
    case DisturbanceTerm::Kind::step: return "step";
    case DisturbanceTerm::Kind::sine: return "sine";
    case DisturbanceTerm::Kind::noise: return "noise";
  }
  return "?";
}

Disturbance::Disturbance(const std::vector<DisturbanceTerm>& terms) : terms_(terms) {
  for (const DisturbanceTerm& term : terms) {
    switch (term.kind) {
      case DisturbanceTerm::Kind::constant: constant_ += term.value; break;
      case DisturbanceTerm::Kind::step: steps_.push_back({term.t_step, term.value, true}); break;
      case DisturbanceTerm::Kind::sine: sines_.push_back({term.amplitude, term.omega, term.phase, true}); break;
      case DisturbanceTerm::Kind::noise: {
        SplitMix64 rng{term.seed};
        const double amplitude = term.rms * std::sqrt(2.0 / term.components);
        for (int j = 0; j < term.components; ++j) {
          const double omega = term.omega_c * (1.0 - rng.uniform());  // (0, omega_c]
          const double phase = 2.0 * std::numbers::pi * rng.uniform();
          sines_.push_back({amplitude, omega, phase, true});
        }
        break;
      }
    }
  }
}

}  // namespace smctune
