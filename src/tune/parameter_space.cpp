#include "tune/parameter_space.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "util/study_error.hpp"
#include "sim/controller_parameters.hpp"

namespace smctune {

double SpaceCoordinate::value(double y) const {
  const double t = std::clamp(y, 0.0, 1.0);
  const double v = log_scale ? std::exp(std::log(lower) + t * (std::log(upper) - std::log(lower)))
                             : lower + t * (upper - lower);
  return std::clamp(v, lower, upper);
}

double SpaceCoordinate::decision(double v) const {
  const double c = std::clamp(v, lower, upper);
  const double y = log_scale ? (std::log(c) - std::log(lower)) / (std::log(upper) - std::log(lower))
                             : (c - lower) / (upper - lower);
  return std::clamp(y, 0.0, 1.0);
}

double eps1_on_continuity_grid(double share, double S) {
  // ulp of S's binade: every multiple of it in (0, S] is a double, and so is S - eps1.
  const double ulp = std::ldexp(1.0, std::ilogb(S) - 52);
  const double eps1 = std::round(share * S / ulp) * ulp;
  return std::clamp(eps1, ulp, S - ulp);
}

double on_fixed_time_grid(double a) {
  constexpr double grid = 0x1p-52;
  return std::clamp(std::round(a / grid) * grid, grid, 1.0 - grid);
}

ParameterSpace ParameterSpace::build(const ControllerSpec& baseline, bool study_fixed_time,
                                     const TuneSettings& settings) {
  ParameterSpace space;
  space.law_ = settings.law;
  space.constraint_ = settings.constraint;
  space.fixed_time_ = settings.fixed_time.value_or(study_fixed_time);
  space.baseline_ = baseline;
  space.baseline_.law = settings.law;
  space.base_ = space.baseline_;

  const auto refuse = [](const std::string& at, const std::string& key, const std::string& rule, const std::string& got) {
    throw StudyError(at + ": key 'tune." + key + "': rule " + rule + ", got " + got);
  };
  const auto is_named = [&](const std::string& name) {
    return std::any_of(settings.free.begin(), settings.free.end(), [&](const auto& p) { return p.name == name; }) ||
           std::any_of(settings.fixed.begin(), settings.fixed.end(), [&](const auto& p) { return p.name == name; });
  };
  // fixed_time may come from [controller]: the same refusal as the section parser's.
  if (space.fixed_time_)
    for (const char* name : {"alpha2", "beta1"})
      if (is_named(name))
        refuse(settings.at, std::string("free.") + name,
               "under fixed_time (from [controller]) alpha2 = 2 - alpha1 and beta1 = 2 - beta2 are computed", name);

  const ReachingGains& g0 = baseline.gains;
  space.fixed_eps1_share_ = g0.eps1 / (g0.k + g0.k1 + g0.k2);
  for (const auto& f : settings.fixed) {
    if (f.name == "eps1_share") space.fixed_eps1_share_ = f.value;
    else controller_parameter(space.base_, f.name) = f.value;
  }
  if (space.eliminates_eps2() && !(space.fixed_eps1_share_ > 0.0 && space.fixed_eps1_share_ < 1.0))
    refuse(settings.at, "fixed.eps1_share", "0 < eps1 / (k + k1 + k2) < 1 at the baseline",
           std::to_string(space.fixed_eps1_share_));
  for (const auto& p : settings.free) space.coordinates_.push_back({p.name, p.lower, p.upper, p.log_scale});
  return space;
}

ControllerSpec ParameterSpace::controller(std::span<const double> y) const {
  ControllerSpec spec = base_;
  double share = fixed_eps1_share_;
  for (std::size_t i = 0; i < coordinates_.size(); ++i) {
    const SpaceCoordinate& c = coordinates_[i];
    const double v = c.value(y[i]);
    if (c.name == "eps1_share") share = v;
    else controller_parameter(spec, c.name) = v;
  }
  ReachingGains& g = spec.gains;
  if (eliminates_eps2()) {
    const double S = g.k + g.k1 + g.k2;
    g.eps1 = eps1_on_continuity_grid(share, S);
    g.eps2 = S - g.eps1;
  }
  if (fixed_time_) {
    g.alpha1 = on_fixed_time_grid(g.alpha1);
    g.alpha2 = 2.0 - g.alpha1;
    g.beta2 = on_fixed_time_grid(g.beta2);
    g.beta1 = 2.0 - g.beta2;
  }
  return spec;
}

std::vector<double> ParameterSpace::decision(const ControllerSpec& spec) const {
  std::vector<double> y(coordinates_.size());
  for (std::size_t i = 0; i < coordinates_.size(); ++i) {
    const SpaceCoordinate& c = coordinates_[i];
    const double v = c.name == "eps1_share" ? spec.gains.eps1 / (spec.gains.k + spec.gains.k1 + spec.gains.k2)
                                            : controller_parameter(spec, c.name);
    y[i] = c.decision(v);
  }
  return y;
}

std::vector<double> ParameterSpace::values(std::span<const double> y) const {
  std::vector<double> v(coordinates_.size());
  for (std::size_t i = 0; i < coordinates_.size(); ++i) v[i] = coordinates_[i].value(y[i]);
  return v;
}

}  // namespace smctune
