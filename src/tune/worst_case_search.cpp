#include "tune/worst_case_search.hpp"

#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include <nlopt.hpp>

namespace smctune {
namespace {

struct SearchState {
  const std::function<double(std::span<const double>)>* g;
  WorstCaseSearchResult* best;
  std::size_t offset;  // evaluations before this search (the sample)
  std::size_t budget;
  std::exception_ptr error;
  nlopt::opt* running = nullptr;
};

double objective(unsigned n, const double* x, double*, void* data) {
  auto& s = *static_cast<SearchState*>(data);
  if (s.best->evaluations >= s.budget) {
    s.running->force_stop();
    return -std::numeric_limits<double>::infinity();
  }
  try {
    const double v = (*s.g)(std::span<const double>(x, n));
    ++s.best->evaluations;
    const double value = std::isfinite(v) ? v : -std::numeric_limits<double>::infinity();
    if (value > s.best->value) {
      s.best->value = value;
      s.best->worst.assign(x, x + n);
      s.best->found_at = s.offset + s.best->evaluations;
    }
    return value;
  } catch (...) {
    s.error = std::current_exception();
    s.running->force_stop();
    return -std::numeric_limits<double>::infinity();
  }
}

void run_stage(nlopt::algorithm algorithm, std::size_t stage_budget, std::vector<double> start, SearchState& s,
               std::size_t dimension) {
  if (stage_budget == 0) return;
  nlopt::opt opt(algorithm, static_cast<unsigned>(dimension));
  opt.set_lower_bounds(std::vector<double>(dimension, 0.0));
  opt.set_upper_bounds(std::vector<double>(dimension, 1.0));
  opt.set_max_objective(objective, &s);
  opt.set_maxeval(static_cast<int>(stage_budget));
  if (algorithm == nlopt::LN_BOBYQA) opt.set_initial_step(0.1);
  s.running = &opt;
  double value = 0.0;
  try {
    opt.optimize(start, value);
  } catch (const nlopt::forced_stop&) {
  } catch (const std::runtime_error&) {
    // NLopt's generic failure (e.g. a degenerate trust region): the best point so far stands.
  }
  s.running = nullptr;
  if (s.error) std::rethrow_exception(s.error);
}

}  // namespace

WorstCaseSearchResult maximise_over_unit_box(const std::function<double(std::span<const double>)>& g,
                                             std::size_t dimension, std::span<const std::vector<double>> sample,
                                             std::span<const double> sample_values, std::size_t budget) {
  if (dimension == 0) throw std::invalid_argument("maximise_over_unit_box: dimension 0");
  if (sample.size() != sample_values.size())
    throw std::invalid_argument("maximise_over_unit_box: one value per sample point");
  WorstCaseSearchResult best;
  best.value = -std::numeric_limits<double>::infinity();
  best.worst.assign(dimension, 0.5);
  for (std::size_t i = 0; i < sample.size(); ++i)
    if (std::isfinite(sample_values[i]) && sample_values[i] > best.value) {
      best.value = sample_values[i];
      best.worst = sample[i];
      best.found_at = i + 1;
    }
  SearchState s{&g, &best, sample.size(), budget / 2, nullptr};
  run_stage(nlopt::GN_DIRECT_L, budget / 2, best.worst, s, dimension);
  s.budget = budget;
  run_stage(nlopt::LN_BOBYQA, budget - best.evaluations, best.worst, s, dimension);
  return best;
}

}  // namespace smctune
