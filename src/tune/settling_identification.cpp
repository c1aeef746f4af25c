#include "tune/settling_identification.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <nlopt.hpp>

#include "sim/controller_parameters.hpp"

namespace smctune {
namespace {

// Coordinates scaled to [0, 1] (log for a log-scaled parameter) and back.
double to_natural(const IdentifiedParameter& p, double y) {
  y = std::clamp(y, 0.0, 1.0);
  return p.log_scale ? std::exp(std::log(p.lower) + y * (std::log(p.upper) - std::log(p.lower)))
                     : p.lower + y * (p.upper - p.lower);
}
std::string result_text(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "SUCCESS";
    case nlopt::STOPVAL_REACHED: return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "MAXTIME_REACHED";
    case nlopt::ROUNDOFF_LIMITED: return "ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP: return "FORCED_STOP";
    default: return "FAILURE";
  }
}

struct Search {
  const std::vector<SettlingCase>& cases;
  const SettlingIdentificationSettings& settings;
  std::vector<std::pair<std::vector<double>, double>> evaluated;  // unit coordinates, residual

  std::vector<double> natural(const std::vector<double>& y) const {
    std::vector<double> x(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) x[i] = to_natural(settings.parameters[i], y[i]);
    return x;
  }

  double residual(const std::vector<double>& y) {
    const std::vector<double> x = natural(y);
    double sum = 0.0;
    for (const SettlingCase& c : cases) {
      const SettlingCaseResult r = simulate_settling_case(c, settings.parameters, x);
      sum += (r.pendulum - c.pendulum) * (r.pendulum - c.pendulum) + (r.cart - c.cart) * (r.cart - c.cart);
    }
    const double rms = std::sqrt(sum / (2.0 * static_cast<double>(cases.size())));
    std::vector<double> clamped(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) clamped[i] = std::clamp(y[i], 0.0, 1.0);
    evaluated.emplace_back(clamped, rms);
    return rms;
  }

  // LN_NELDERMEAD over the coordinates not in `held` from y (held ones stay).
  std::pair<std::vector<double>, double> local(std::vector<double> y, const std::vector<bool>& held, int evaluations,
                                               std::string* termination) {
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < y.size(); ++i)
      if (!held[i]) free.push_back(i);
    if (free.empty()) return {y, residual(y)};
    nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(free.size()));
    opt.set_lower_bounds(std::vector<double>(free.size(), 0.0));
    opt.set_upper_bounds(std::vector<double>(free.size(), 1.0));
    opt.set_initial_step(std::vector<double>(free.size(), 0.1));
    opt.set_maxeval(evaluations);
    opt.set_xtol_abs(1e-4);
    struct Context {
      Search* search;
      std::vector<double>* y;
      const std::vector<std::size_t>* free;
    } context{this, &y, &free};
    opt.set_min_objective(
        [](unsigned n, const double* z, double*, void* data) {
          auto* c = static_cast<Context*>(data);
          std::vector<double> point = *c->y;
          for (unsigned i = 0; i < n; ++i) point[(*c->free)[i]] = z[i];
          return c->search->residual(point);
        },
        &context);
    std::vector<double> z(free.size());
    for (std::size_t i = 0; i < free.size(); ++i) z[i] = std::clamp(y[free[i]], 0.0, 1.0);
    double best = 0.0;
    nlopt::result r = nlopt::FAILURE;
    try {
      r = opt.optimize(z, best);
    } catch (const std::exception&) {
      best = residual(y);
    }
    if (termination) *termination = result_text(r);
    for (std::size_t i = 0; i < free.size(); ++i) y[free[i]] = z[i];
    return {y, best};
  }
};

}  // namespace

SettlingCaseResult simulate_settling_case(const SettlingCase& c, const std::vector<IdentifiedParameter>& parameters,
                                          const std::vector<double>& values) {
  ClosedLoopSpec spec = c.spec;
  spec.options.record_every = 0;
  for (std::size_t i = 0; i < parameters.size(); ++i) controller_parameter(spec.controller, parameters[i].name) = values[i];
  const SimulationResult r = simulate(spec);
  SettlingCaseResult out;
  out.label = c.label;
  out.status = r.status;
  const double horizon = spec.options.horizon;
  const bool ok = r.status == SimulationStatus::completed;
  out.pendulum = ok && std::isfinite(r.metrics.settling_time_x1) ? r.metrics.settling_time_x1 : horizon;
  out.cart = ok && std::isfinite(r.metrics.settling_time_x3) ? r.metrics.settling_time_x3 : horizon;
  out.pendulum_target = c.pendulum;
  out.cart_target = c.cart;
  return out;
}

namespace {

using ScoredPoint = std::pair<double, std::vector<double>>;  // residual, unit-box point

// Global stage: NLopt GN_DIRECT_L (deterministic, derivative-free, divides the box where
// r is lowest) over the unit box, then seeded random starts (and the centre when neither
// ran); every point is kept in search.evaluated.
void global_stage(Search& search, const SettlingIdentificationSettings& s, SettlingIdentification& out) {
  const std::size_t n = s.parameters.size();
  if (s.global_evaluations > 0) {
    nlopt::opt global(nlopt::GN_DIRECT_L, static_cast<unsigned>(n));
    global.set_lower_bounds(std::vector<double>(n, 0.0));
    global.set_upper_bounds(std::vector<double>(n, 1.0));
    global.set_maxeval(s.global_evaluations);
    global.set_min_objective(
        [](unsigned m, const double* y, double*, void* data) {
          return static_cast<Search*>(data)->residual(std::vector<double>(y, y + m));
        },
        &search);
    std::vector<double> y(n, 0.5);
    double r = 0.0;
    try {
      out.local_terminations.push_back("global GN_DIRECT_L: " + result_text(global.optimize(y, r)));
    } catch (const std::exception& e) {
      out.local_terminations.push_back(std::string("global GN_DIRECT_L: ") + e.what());
    }
  }
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < s.starts; ++i) {
    std::vector<double> y(n);
    for (auto& v : y) v = unit(rng);
    search.residual(y);
  }
  if (search.evaluated.empty()) search.residual(std::vector<double>(n, 0.5));  // no global stage, no start
}

// The evaluated points by residual, and the best of them at least 0.1 apart (max norm,
// unit coordinates), at most `count`.
std::vector<ScoredPoint> distinct_starts(const std::vector<ScoredPoint>& sorted, std::size_t n, int count) {
  std::vector<ScoredPoint> distinct;
  for (const auto& st : sorted) {
    const bool near = std::any_of(distinct.begin(), distinct.end(), [&](const auto& d) {
      double gap = 0.0;
      for (std::size_t i = 0; i < n; ++i) gap = std::max(gap, std::abs(d.second[i] - st.second[i]));
      return gap < 0.1;
    });
    if (!near) distinct.push_back(st);
    if (static_cast<int>(distinct.size()) >= count) break;
  }
  return distinct;
}

// best <- the least residual of every evaluation so far (a local search reports its own
// best, which is one of them).
void best_of_evaluated(const Search& search, double& best, std::vector<double>& best_y) {
  for (const auto& [y, r] : search.evaluated)
    if (r < best) {
      best = r;
      best_y = y;
    }
}

// Profiles: each coordinate held at profile_points values across its range, the others
// re-optimised from the best point.
std::vector<std::vector<SettlingProfilePoint>> profiles_of(Search& search, const SettlingIdentificationSettings& s,
                                                           const std::vector<double>& best_y) {
  const std::size_t n = s.parameters.size();
  std::vector<std::vector<SettlingProfilePoint>> profiles(n);
  if (s.profile_points <= 1) return profiles;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < s.profile_points; ++k) {
      std::vector<double> y = best_y;
      y[i] = static_cast<double>(k) / static_cast<double>(s.profile_points - 1);
      std::vector<bool> held(n, false);
      held[i] = true;
      const auto [py, r] = search.local(y, held, s.profile_evaluations, nullptr);
      profiles[i].push_back({to_natural(s.parameters[i], y[i]), r});
    }
  }
  return profiles;
}

// The identified values, their consistent spread (every point within consistent_within of
// the best), and the cases re-simulated at them.
void finish_identification(const Search& search, const std::vector<SettlingCase>& cases,
                           const SettlingIdentificationSettings& s, double best, const std::vector<double>& best_y,
                           std::vector<std::vector<SettlingProfilePoint>> profiles, SettlingIdentification& out) {
  const std::size_t n = s.parameters.size();
  const std::vector<double> x = search.natural(best_y);
  out.values.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.values[i].name = s.parameters[i].name;
    out.values[i].value = x[i];
    out.values[i].consistent_min = out.values[i].consistent_max = x[i];
    out.values[i].profile = std::move(profiles[i]);
  }
  for (const auto& [y, r] : search.evaluated) {
    if (r > best + s.consistent_within) continue;
    ++out.consistent_points;
    for (std::size_t i = 0; i < n; ++i) {
      const double v = to_natural(s.parameters[i], y[i]);
      out.values[i].consistent_min = std::min(out.values[i].consistent_min, v);
      out.values[i].consistent_max = std::max(out.values[i].consistent_max, v);
    }
  }
  out.evaluations = search.evaluated.size();
  double sum = 0.0;
  for (const SettlingCase& c : cases) {
    SettlingCaseResult r = simulate_settling_case(c, s.parameters, x);
    sum += (r.pendulum - c.pendulum) * (r.pendulum - c.pendulum) + (r.cart - c.cart) * (r.cart - c.cart);
    out.max_abs_error = std::max({out.max_abs_error, std::abs(r.pendulum - c.pendulum), std::abs(r.cart - c.cart)});
    out.cases.push_back(r);
  }
  out.residual = std::sqrt(sum / (2.0 * static_cast<double>(cases.size())));
}

}  // namespace

SettlingIdentification identify_settling_parameters(const std::vector<SettlingCase>& cases,
                                                    const SettlingIdentificationSettings& s) {
  if (cases.empty()) throw std::invalid_argument("settling identification: no case");
  if (s.parameters.empty()) throw std::invalid_argument("settling identification: no parameter");
  for (const auto& p : s.parameters)
    if (!(p.lower < p.upper) || (p.log_scale && !(p.lower > 0.0)))
      throw std::invalid_argument("settling identification: bad range of " + p.name);
  Search search{cases, s, {}};
  const std::size_t n = s.parameters.size();

  // Global stage and random starts; the best distinct points of both refined by local searches.
  SettlingIdentification out;
  global_stage(search, s, out);
  std::vector<ScoredPoint> starts;
  for (const auto& [y, r] : search.evaluated) starts.emplace_back(r, y);
  std::stable_sort(starts.begin(), starts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> best_y = starts.front().second;
  double best = starts.front().first;
  for (const auto& st : distinct_starts(starts, n, s.local_searches)) {
    std::string termination;
    auto [y, r] = search.local(st.second, std::vector<bool>(n, false), s.local_evaluations, &termination);
    out.local_terminations.push_back("local LN_NELDERMEAD: " + termination);
    if (r < best) {
      best = r;
      best_y = y;
    }
  }
  best_of_evaluated(search, best, best_y);
  std::vector<std::vector<SettlingProfilePoint>> profiles = profiles_of(search, s, best_y);
  best_of_evaluated(search, best, best_y);
  finish_identification(search, cases, s, best, best_y, std::move(profiles), out);
  return out;
}

}  // namespace smctune
