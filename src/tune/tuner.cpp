#include "tune/tuner.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <optional>
#include <sstream>

#include <nlopt.hpp>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "tune/constraint_residuals.hpp"
#include "tune/feasibility_ranking.hpp"
#include "tune/generation_replay.hpp"
#include "tune/nlopt_algorithm.hpp"
#include "tune/pagmo_problem.hpp"
#include "util/seed_mixing.hpp"

namespace smctune {
namespace {

using Clock = std::chrono::steady_clock;

std::string result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "SUCCESS";
    case nlopt::STOPVAL_REACHED: return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "MAXTIME_REACHED";
    case nlopt::FORCED_STOP: return "FORCED_STOP";
    case nlopt::ROUNDOFF_LIMITED: return "ROUNDOFF_LIMITED";
    case nlopt::OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case nlopt::INVALID_ARGS: return "INVALID_ARGS";
    case nlopt::FAILURE: return "FAILURE";
    default: return "UNKNOWN";
  }
}

Termination termination_of(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return {TuneTermination::converged, {}};
    case nlopt::STOPVAL_REACHED: return {TuneTermination::stop_value, {}};
    case nlopt::FTOL_REACHED: return {TuneTermination::ftol_reached, {}};
    case nlopt::XTOL_REACHED: return {TuneTermination::xtol_reached, {}};
    case nlopt::MAXEVAL_REACHED: return {TuneTermination::evaluation_budget, {}};
    case nlopt::MAXTIME_REACHED: return {TuneTermination::time_budget, {}};
    default: return {TuneTermination::other_result, result_name(r)};
  }
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

struct RunState;

// The data of one requirement's NLopt constraint callback.
struct ConstraintSlot {
  RunState* state;
  std::size_t index;
};

// Everything the NLopt callbacks need; lives on run_tuner's stack.
struct RunState {
  RunState(const ParameterSpace& sp, const TuningCost& c, const TuneSettings& st, const TuneRunOptions& o)
      : space(sp), cost(c), settings(st), options(o) {}
  const ParameterSpace& space;
  const TuningCost& cost;
  const TuneSettings& settings;
  const TuneRunOptions& options;
  const std::vector<EvaluationRecord>* replay = nullptr;
  TuneSummary summary;
  nlopt::opt* active = nullptr;
  int stage = 0;
  long stage_evaluations = 0;
  long stage_cap = 0;
  Clock::time_point start;
  Clock::time_point stage_deadline = Clock::time_point::max();
  Clock::time_point run_deadline = Clock::time_point::max();
  long stage_first_index = 0;   // index of the stage's first evaluation
  bool nlopt_constraints = false;  // this stage hands the requirements to NLopt
  std::vector<ConstraintSlot> slots;  // one per requirement constraint of the stage
  std::exception_ptr error;
  std::vector<double> error_point;
  std::optional<TuneTermination> stop_reason;  // why we force-stopped NLopt (nothing if we did not)
  // Costs evaluated ahead of their turn (a pagmo generation, tune/generation_replay.hpp),
  // by the point's bits, taken by their evaluations in the sequential order; cleared when
  // the stage ends.
  std::map<GenerationReplay::Key, CostOutcome> prefetched;

  void stop(TuneTermination reason) {
    if (!stop_reason) stop_reason = reason;
    if (active) active->force_stop();
  }

  std::string describe_point(const std::vector<double>& y) const {
    std::ostringstream os;
    os.precision(17);
    const auto values = space.values(y);
    for (std::size_t i = 0; i < values.size(); ++i)
      os << (i ? ", " : "") << space.coordinates()[i].name << " = " << values[i];
    return os.str();
  }

  std::size_t constraint_count() const { return cost.constraint_names.size(); }

  // The next evaluation replays the --resume log.
  bool replaying_log() const { return replay && summary.history.size() < replay->size(); }

  // Why the next evaluation stops the run, if it does: SIGINT, the stage's cap or a time
  // budget. A point already evaluated (a generation evaluated together, which is "the
  // evaluation in progress") is still logged after a SIGINT or the deadline.
  std::optional<TuneTermination> stop_due(bool evaluated) const {
    if (options.interrupt && options.interrupt->load() && !evaluated) return TuneTermination::interrupted;
    if (stage_evaluations >= stage_cap) return TuneTermination::evaluation_budget;
    const auto now = Clock::now();
    if ((now >= run_deadline || now >= stage_deadline) && !evaluated) return TuneTermination::time_budget;
    return std::nullopt;
  }

  // Evaluates `points` together (TuningCost::evaluate_many); their evaluations in the
  // sequential order then take the outcomes (sample_at) instead of simulating. Should
  // evaluate_many throw or answer with another count, every point is evaluated alone, so
  // a failure is still reported at its own evaluation (the one fallback for every cost).
  void prefetch(const std::vector<std::vector<double>>& points) {
    std::vector<ControllerSpec> controllers;
    std::vector<std::size_t> which;
    for (std::size_t i = 0; i < points.size(); ++i) {
      try {
        controllers.push_back(space.controller(points[i]));
        which.push_back(i);
      } catch (...) {
        prefetched[GenerationReplay::key_of(points[i])].error = std::current_exception();
      }
    }
    std::vector<CostOutcome> outcomes;
    try {
      outcomes = cost.evaluate_many(controllers);
    } catch (...) {
      outcomes.clear();
    }
    if (outcomes.size() != controllers.size()) {
      outcomes.assign(controllers.size(), CostOutcome{});
      for (std::size_t j = 0; j < controllers.size(); ++j) {
        try {
          outcomes[j].sample = cost.evaluate(controllers[j]);
        } catch (...) {
          outcomes[j].error = std::current_exception();
        }
      }
    }
    for (std::size_t j = 0; j < which.size(); ++j)
      prefetched[GenerationReplay::key_of(points[which[j]])] = std::move(outcomes[j]);
  }

  // The cost at y: prefetched (kept until the stage ends: a point the algorithm asks for
  // twice takes it twice), else evaluated now.
  CostSample sample_at(const std::vector<double>& y) {
    if (!prefetched.empty()) {
      const auto it = prefetched.find(GenerationReplay::key_of(y));
      if (it != prefetched.end()) {
        if (it->second.error) std::rethrow_exception(it->second.error);
        return it->second.sample;
      }
    }
    return cost.evaluate(space.controller(y));
  }

  RankedCandidate candidate(const EvaluationRecord& r) const {
    return {r.cost, record_violation(r, constraint_count())};
  }

  // The value this stage's algorithm minimises for a record: J itself when there are no
  // requirements or NLopt handles them as constraints, else the feasibility-first scalar.
  double objective_value(const EvaluationRecord& r) const {
    if (constraint_count() == 0 || nlopt_constraints) return r.cost;
    return feasibility_first_value(candidate(r));
  }

  double stopping_objective() const {
    return summary.best_index >= 0 ? objective_value(summary.history[static_cast<std::size_t>(summary.best_index)])
                                   : settings.nonfinite_cost;
  }

  bool is_prefetched(const std::vector<double>& y) const {
    return !prefetched.empty() && prefetched.contains(GenerationReplay::key_of(y));
  }

  // Evaluates (or replays) the point; null when the run is stopping instead.
  const EvaluationRecord* evaluate_record(const std::vector<double>& y) {
    if (const auto reason = stop_due(is_prefetched(y))) {
      stop(*reason);
      return nullptr;
    }
    EvaluationRecord record;
    record.index = static_cast<long>(summary.history.size());
    record.stage = stage;
    record.decision = y;
    bool replayed = false;
    if (replay && record.index < static_cast<long>(replay->size())) {
      const EvaluationRecord& logged = (*replay)[static_cast<std::size_t>(record.index)];
      if (logged.stage != stage || !same_bits(logged.decision, y))
        throw std::runtime_error("--resume: evaluation " + std::to_string(record.index) +
                                 " asks for a point the log does not hold there (the log was written by a different "
                                 "build or a run with a time budget); start without --resume");
      record = logged;
      replayed = true;
      ++summary.replayed;
    } else {
      const CostSample sample = sample_at(y);
      if (sample.objectives.size() != cost.objective_names.size())
        throw std::logic_error("cost returned " + std::to_string(sample.objectives.size()) + " objectives, expected " +
                               std::to_string(cost.objective_names.size()));
      if (sample.constraints.size() != constraint_count())
        throw std::logic_error("cost returned " + std::to_string(sample.constraints.size()) + " constraints, expected " +
                               std::to_string(constraint_count()));
      record.cost = std::isfinite(sample.cost) ? sample.cost : settings.nonfinite_cost;
      record.objectives = sample.objectives;
      for (double g : sample.constraints) record.objectives.push_back(std::isfinite(g) ? g : settings.nonfinite_cost);
      if (options.log) options.log->append(record);
    }
    summary.history.push_back(record);
    ++stage_evaluations;
    if (summary.best_index < 0 ||
        ranks_before(candidate(record), candidate(summary.history[static_cast<std::size_t>(summary.best_index)]))) {
      summary.best_index = record.index;
      summary.best_cost = record.cost;
      summary.best_decision = record.decision;
    }
    if (options.progress)
      options.progress->update(static_cast<long>(summary.history.size()), settings.total_evaluation_budget(),
                               summary.best_cost, stage, static_cast<int>(settings.stages.size()),
                               settings.stages[static_cast<std::size_t>(stage)].algorithm, replayed);
    // A SIGINT that arrived during the evaluation stops the run now (the record is
    // logged); in a pagmo stage the next point that is not evaluated yet stops it.
    if (options.interrupt && options.interrupt->load() && prefetched.empty()) stop(TuneTermination::interrupted);
    return &summary.history.back();
  }

  // With NLopt constraints, NLopt asks for the objective and each constraint at one
  // point (in an order of its choosing): the stage's last evaluation is reused when it
  // is the same point, bit for bit. Unconstrained stages evaluate every call.
  const EvaluationRecord* cached_or_evaluate(const std::vector<double>& y) {
    if (nlopt_constraints && !summary.history.empty() && summary.history.back().index >= stage_first_index &&
        same_bits(summary.history.back().decision, y))
      return &summary.history.back();
    return evaluate_record(y);
  }

  double evaluate(const std::vector<double>& y) {
    const EvaluationRecord* r = cached_or_evaluate(y);
    return r ? objective_value(*r) : stopping_objective();
  }

  // g_i at y.
  double constraint(const std::vector<double>& y, std::size_t i) {
    const EvaluationRecord* r = cached_or_evaluate(y);
    if (!r) return 0.0;  // stopping: NLopt discards the value
    return r->objectives[cost.objective_names.size() + i];
  }
};

double objective_callback(const std::vector<double>& y, std::vector<double>& gradient, void* data) {
  auto* state = static_cast<RunState*>(data);
  (void)gradient;  // derivative-free algorithms only: never requested
  try {
    return state->evaluate(y);
  } catch (...) {
    if (!state->error) {
      state->error = std::current_exception();
      state->error_point = y;
      state->stop_reason = TuneTermination::failed;
    }
    state->active->force_stop();
    return state->stopping_objective();
  }
}

double continuity_callback(const std::vector<double>& y, std::vector<double>& gradient, void* data) {
  auto* state = static_cast<RunState*>(data);
  (void)gradient;
  try {
    return continuity_residual(state->space.controller(y).gains);
  } catch (...) {
    if (!state->error) {
      state->error = std::current_exception();
      state->error_point = y;
      state->stop_reason = TuneTermination::failed;
    }
    state->active->force_stop();
    return 0.0;
  }
}

double requirement_callback(const std::vector<double>& y, std::vector<double>& gradient, void* data) {
  auto* slot = static_cast<ConstraintSlot*>(data);
  RunState* state = slot->state;
  (void)gradient;
  try {
    return state->constraint(y, slot->index);
  } catch (...) {
    if (!state->error) {
      state->error = std::current_exception();
      state->error_point = y;
      state->stop_reason = TuneTermination::failed;
    }
    state->active->force_stop();
    return 0.0;
  }
}

void configure_stopping(nlopt::opt& opt, const TuneStage& stage, long cap, double max_time) {
  opt.set_maxeval(static_cast<int>(std::min<long>(cap, 2000000000L)));
  if (max_time > 0.0) opt.set_maxtime(max_time);
  if (stage.ftol_rel > 0.0) opt.set_ftol_rel(stage.ftol_rel);
  if (stage.xtol_rel > 0.0) opt.set_xtol_rel(stage.xtol_rel);
}

// The requirements of the stage: NLopt inequality constraints g_i <= 0 (tolerance 0) when
// its algorithm takes them, else nothing here (the objective ranks feasibility-first).
void configure_requirements(RunState& state, nlopt::opt& opt, const TuneStage& stage) {
  const std::size_t count = state.cost.constraint_names.size();
  state.nlopt_constraints = count > 0 && stage_takes_inequalities(stage);
  state.slots.clear();
  state.slots.reserve(count);  // stable addresses: NLopt keeps pointers to them
  if (state.nlopt_constraints)
    for (std::size_t c = 0; c < count; ++c) {
      state.slots.push_back({&state, c});
      opt.add_inequality_constraint(requirement_callback, &state.slots.back(), 0.0);
    }
}

// NLopt for a stage: the unit box, the objective, the stopping rules (the stage's and
// what is left of the run's time budget), population, initial step, the local optimiser
// and the equality constraint when the space has one.
void configure_stage(RunState& state, nlopt::opt& opt, const TuneStage& stage, const NloptAlgorithmInfo& info) {
  const ParameterSpace& space = state.space;
  const TuneSettings& settings = state.settings;
  const std::size_t n = space.dimension();
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(objective_callback, &state);
  double max_time = stage.max_time;
  if (settings.max_time > 0.0) {
    const double left = settings.max_time - std::chrono::duration<double>(Clock::now() - state.start).count();
    max_time = max_time > 0.0 ? std::min(max_time, std::max(left, 1e-3)) : std::max(left, 1e-3);
  }
  configure_stopping(opt, stage, stage.max_evaluations, max_time);
  if (stage.population > 0) opt.set_population(static_cast<unsigned>(stage.population));
  if (stage.initial_step > 0.0 && !info.global) opt.set_initial_step(stage.initial_step);
  if (info.needs_local) {
    const NloptAlgorithmInfo& local_info = *find_nlopt_algorithm(stage.local);
    nlopt::opt local(local_info.id, static_cast<unsigned>(n));
    local.set_lower_bounds(std::vector<double>(n, 0.0));
    local.set_upper_bounds(std::vector<double>(n, 1.0));
    local.set_maxeval(static_cast<int>(stage.local_max_evaluations));
    local.set_xtol_rel(stage.xtol_rel > 0.0 ? stage.xtol_rel : 1e-4);
    if (stage.ftol_rel > 0.0) local.set_ftol_rel(stage.ftol_rel);
    if (stage.initial_step > 0.0) local.set_initial_step(stage.initial_step);
    opt.set_local_optimizer(local);
  }
  if (space.has_equality_constraint()) opt.add_equality_constraint(continuity_callback, &state, settings.equality_tolerance);
  configure_requirements(state, opt, stage);
}

// Runs stage i from the best point so far and records how it ended.
void run_stage(RunState& state, nlopt::opt& opt, std::size_t i, const TuneStage& stage, StageSummary& ss) {
  state.active = &opt;
  state.stage = static_cast<int>(i);
  state.stage_evaluations = 0;
  state.stage_first_index = static_cast<long>(state.summary.history.size());
  state.stage_cap = stage.max_evaluations;
  ss.constraint_handling = state.cost.constraint_names.empty() ? "none"
                           : state.nlopt_constraints           ? "nlopt inequality constraints"
                                                               : "feasibility-first ranking";
  state.stage_deadline = stage.max_time > 0.0
                             ? Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stage.max_time))
                             : Clock::time_point::max();
  std::vector<double> x = state.summary.best_index >= 0 ? state.summary.best_decision : state.summary.start_decision;
  double f = 0.0;
  try {
    const nlopt::result r = opt.optimize(x, f);
    ss.nlopt_result = result_name(r);
    ss.termination = termination_of(r);
  } catch (const nlopt::forced_stop&) {
    ss.nlopt_result = "FORCED_STOP";
    ss.termination = {state.stop_reason.value_or(TuneTermination::forced_stop), {}};
  } catch (const nlopt::roundoff_limited&) {
    ss.nlopt_result = "ROUNDOFF_LIMITED";
    ss.termination = {TuneTermination::roundoff_limited, {}};
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("NLopt refused stage " + std::to_string(i) + " (" + stage.algorithm + "): " + e.what());
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::runtime_error& e) {
    ss.nlopt_result = "FAILURE";
    ss.termination = {TuneTermination::nlopt_failure, e.what()};
  }
  state.active = nullptr;
  ss.evaluations = state.stage_evaluations;
  ss.best_cost = state.summary.best_cost;
}

// Thrown out of the pagmo fitness when the run stops (cap, time, SIGINT, an error).
struct PagmoStageStopped {};

// The population of a pagmo stage: `population`, else 4 + 3 ln n for cmaes and xnes (n:
// the search's dimension), 20 for sade and pso; sade at least 7 (its mutation draws
// distinct members).
unsigned pagmo_population_size(const TuneStage& stage, std::size_t n) {
  const std::string& a = stage.algorithm;
  unsigned size = stage.population > 0            ? static_cast<unsigned>(stage.population)
                  : a == "cmaes" || a == "xnes" ? static_cast<unsigned>(4 + std::floor(3.0 * std::log(static_cast<double>(n))))
                                                : 20u;
  if (a == "sade") size = std::max(size, 7u);
  return size;
}

// The pagmo algorithm of a stage: cmaes and xnes with full adaptation and bounds forced,
// sade (variant 2, jDE adaptation), pso (variant 5, inertia 0.7298, c1 = c2 = 2.05, velocity
// at most 0.5 of the box, lbest topology of 4 neighbours).
pagmo::algorithm pagmo_algorithm(const std::string& a, unsigned generations, double step, double ftol, double xtol,
                                 unsigned seed) {
  if (a == "cmaes") return pagmo::algorithm{pagmo::cmaes(generations, -1, -1, -1, -1, step, ftol, xtol, false, true, seed)};
  if (a == "xnes") return pagmo::algorithm{pagmo::xnes(generations, -1, -1, -1, step, ftol, xtol, false, true, seed)};
  if (a == "sade") return pagmo::algorithm{pagmo::sade(generations, 2u, 1u, ftol, xtol, false, seed)};
  return pagmo::algorithm{pagmo::pso(generations, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed)};
}

// A pagmo stage (cmaes, xnes, sade, pso): a population of P points (the best point so
// far, then P - 1 drawn from the stage seed: within +-initial_step of it for cmaes and
// xnes, anywhere in the box for sade and pso), evolved until the stage's cap (or its
// tolerances: ftol_rel, xtol_rel as pagmo's ftol, xtol; 0: off). Every fitness call is
// one evaluate() of the tuner, in the algorithm's order, so caps, log, replay and
// feasibility-first ranking are the NLopt stages' own; the simulations behind a
// generation run together when the cost has evaluate_many. P: `population`, else
// 4 + 3 ln n for cmaes and xnes, 20 for sade and pso (sade: at least 7).
void run_pagmo_stage(RunState& state, std::size_t i, const TuneStage& stage, StageSummary& ss) {
  state.active = nullptr;
  state.stage = static_cast<int>(i);
  state.stage_evaluations = 0;
  state.stage_first_index = static_cast<long>(state.summary.history.size());
  state.stage_cap = stage.max_evaluations;
  state.nlopt_constraints = false;
  ss.constraint_handling = state.cost.constraint_names.empty() ? "none" : "feasibility-first ranking";
  state.stage_deadline = stage.max_time > 0.0
                             ? Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stage.max_time))
                             : Clock::time_point::max();
  const std::size_t n = state.space.dimension();
  const std::string& a = stage.algorithm;
  const bool local_start = a == "cmaes" || a == "xnes";
  const unsigned size = pagmo_population_size(stage, n);
  const auto seed = static_cast<unsigned>(ss.nlopt_seed >> 32);
  const double step = stage.initial_step > 0.0 ? stage.initial_step : 0.3;
  const std::function<double(const pagmo::vector_double&)> cost = [&state](const pagmo::vector_double& y) {
    double value = 0.0;
    try {
      value = state.evaluate(std::vector<double>(y.begin(), y.end()));
    } catch (...) {
      if (!state.error) {
        state.error = std::current_exception();
        state.error_point.assign(y.begin(), y.end());
        state.stop_reason = TuneTermination::failed;
      }
      throw PagmoStageStopped{};
    }
    if (state.stop_reason) throw PagmoStageStopped{};
    return value;
  };
  // Whole generations are evaluated together (tune/generation_replay.hpp): the first
  // population, then each generation of cmaes, xnes and sade (drawn whole from the
  // previous one); pso moves its particles one after another, each seeing the ones
  // before it, so after its first population it is evaluated point by point.
  const bool generational = a != "pso";
  GenerationReplay replay(
      1, [&cost](const pagmo::vector_double& y) { return pagmo::vector_double{cost(y)}; },
      [&state](const std::vector<pagmo::vector_double>& points) { state.prefetch(points); },
      [&state, size, generational](std::size_t k) -> std::size_t {
        if (!state.cost.evaluate_many || state.replaying_log() || state.stop_due(false)) return 1;
        const std::size_t in_generation = !generational && k >= size ? 1 : size - k % size;
        return std::min(in_generation, static_cast<std::size_t>(state.stage_cap - state.stage_evaluations));
      });
  const std::function<double(const pagmo::vector_double&)> fitness = [&replay](const pagmo::vector_double& y) {
    return replay.fitness(y)[0];
  };
  const std::vector<double> start = state.summary.best_index >= 0 ? state.summary.best_decision : state.summary.start_decision;
  const auto generations = static_cast<unsigned>(std::max(1L, stage.max_evaluations / static_cast<long>(size) + 1));
  const double ftol = stage.ftol_rel, xtol = stage.xtol_rel;
  ss.nlopt_result = "pagmo";
  try {
    replay.run([&] {
      pagmo::problem prob{ScalarUdp{&fitness, n}};
      pagmo::population pop{prob, 0u, seed};
      pop.push_back(start);
      SplitMix64 draw{stream_seed(ss.nlopt_seed, 0x7061676d6f, n)};
      for (unsigned k = 1; k < size; ++k) {
        pagmo::vector_double y(n);
        for (std::size_t d = 0; d < n; ++d)
          y[d] = local_start ? std::clamp(start[d] + step * (2.0 * draw.uniform() - 1.0), 0.0, 1.0) : draw.uniform();
        pop.push_back(y);
      }
      pagmo_algorithm(a, generations, step, ftol, xtol, seed).evolve(pop);
    });
    ss.termination = {ftol > 0.0 || xtol > 0.0 ? TuneTermination::converged : TuneTermination::evaluation_budget, {}};
  } catch (const PagmoStageStopped&) {
    ss.termination = {state.stop_reason.value_or(TuneTermination::forced_stop), {}};
  }
  state.prefetched.clear();  // the stage's prefetched outcomes (an NLopt stage has none)
  ss.evaluations = state.stage_evaluations;
  ss.best_cost = state.summary.best_cost;
}

// The evaluation that threw, named with its index, stage and point, as TuneEvaluationError.
[[noreturn]] void rethrow_evaluation_error(const RunState& state) {
  const TuneSettings& settings = state.settings;
  std::ostringstream os;
  const long index = static_cast<long>(state.summary.history.size());
  os << "evaluation " << index << " (stage " << state.stage << ", " << settings.stages[static_cast<std::size_t>(state.stage)].algorithm
     << ") at " << state.describe_point(state.error_point)
     << " threw; the run was stopped with NLopt force_stop after " << index << " completed evaluations";
  try {
    std::rethrow_exception(state.error);
  } catch (const std::exception& e) {
    os << ": " << e.what();
  } catch (...) {
    os << ": unknown exception";
  }
  throw TuneEvaluationError(os.str());
}

}  // namespace

bool stage_takes_inequalities(const TuneStage& stage) {
  const std::string& a = stage.algorithm;
  if (a == "GN_ISRES" || a == "LN_COBYLA" || a == "AUGLAG") return true;
  return a == "AUGLAG_EQ" && stage.local == "LN_COBYLA";
}

double record_violation(const EvaluationRecord& record, std::size_t constraint_count) {
  double v = 0.0;
  const std::size_t n = record.objectives.size();
  for (std::size_t i = n - std::min(n, constraint_count); i < n; ++i) v += std::max(0.0, record.objectives[i]);
  return v;
}

std::string Termination::text() const {
  switch (reason) {
    case TuneTermination::converged: return "converged";
    case TuneTermination::stop_value: return "stop value";
    case TuneTermination::ftol_reached: return "tolerance (ftol_rel)";
    case TuneTermination::xtol_reached: return "tolerance (xtol_rel)";
    case TuneTermination::evaluation_budget: return "evaluation budget";
    case TuneTermination::time_budget: return "time budget";
    case TuneTermination::forced_stop: return "forced stop";
    case TuneTermination::roundoff_limited: return "roundoff limited";
    case TuneTermination::interrupted: return "interrupted";
    case TuneTermination::failed: return "failed";
    case TuneTermination::nlopt_failure: return "nlopt failure: " + detail;
    case TuneTermination::other_result: return detail;
    case TuneTermination::not_run: break;
  }
  return "not run";
}

std::uint64_t stage_seed(std::uint64_t seed, std::size_t stage) {
  return splitmix64(splitmix64(seed) + static_cast<std::uint64_t>(stage));
}

TuneSummary run_tuner(const ParameterSpace& space, const TuningCost& cost, const TuneSettings& settings,
                      const TuneRunOptions& options) {
  RunState state(space, cost, settings, options);
  state.start = Clock::now();
  if (options.log && !options.log->replay().empty()) state.replay = &options.log->replay();
  if (settings.max_time > 0.0)
    state.run_deadline = state.start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(settings.max_time));
  state.summary.start_decision = space.decision(space.baseline());
  if (!options.start.empty()) {
    if (options.start.size() != space.dimension())
      throw std::invalid_argument("run_tuner: start point of dimension " + std::to_string(options.start.size()) +
                                  ", space of dimension " + std::to_string(space.dimension()));
    for (std::size_t i = 0; i < options.start.size(); ++i)
      state.summary.start_decision[i] = std::clamp(options.start[i], 0.0, 1.0);
  }

  for (std::size_t i = 0; i < settings.stages.size(); ++i) {
    const TuneStage& stage = settings.stages[i];
    const NloptAlgorithmInfo& info = *find_nlopt_algorithm(stage.algorithm);
    StageSummary ss;
    ss.algorithm = stage.algorithm;
    ss.local = stage.local;
    ss.first_evaluation = static_cast<long>(state.summary.history.size());
    if (state.error || state.stop_reason) {
      ss.termination = {TuneTermination::not_run, {}};
      ss.best_cost = state.summary.best_cost;
      state.summary.stages.push_back(ss);
      continue;
    }
    ss.nlopt_seed = stage_seed(options.seed, i);
    if (info.pagmo) {
      run_pagmo_stage(state, i, stage, ss);
      state.summary.stages.push_back(ss);
      if (state.stop_reason == TuneTermination::evaluation_budget) state.stop_reason.reset();
      if (state.stop_reason == TuneTermination::time_budget && Clock::now() < state.run_deadline) state.stop_reason.reset();
      continue;
    }
    nlopt::srand(static_cast<unsigned long>(ss.nlopt_seed));
    nlopt::opt opt(info.id, static_cast<unsigned>(space.dimension()));
    configure_stage(state, opt, stage, info);
    run_stage(state, opt, i, stage, ss);
    state.summary.stages.push_back(ss);
    // Our own caps stop the stage, not the run; interrupts, time and failures stop both.
    if (state.stop_reason == TuneTermination::evaluation_budget) state.stop_reason.reset();
    if (state.stop_reason == TuneTermination::time_budget && Clock::now() < state.run_deadline) state.stop_reason.reset();
  }
  state.summary.wall_time = std::chrono::duration<double>(Clock::now() - state.start).count();
  if (options.log) options.log->sync();
  if (state.error) rethrow_evaluation_error(state);
  TuneSummary& s = state.summary;
  s.interrupted = state.stop_reason == TuneTermination::interrupted;
  if (s.interrupted) s.termination = {TuneTermination::interrupted, {}};
  else if (state.stop_reason == TuneTermination::time_budget) s.termination = {TuneTermination::time_budget, {}};
  else s.termination = s.stages.empty() ? Termination{TuneTermination::not_run, {}} : s.stages.back().termination;
  if (s.best_index < 0) {  // nothing evaluated (interrupted before the first evaluation)
    s.best_decision = s.start_decision;
    s.best_cost = settings.nonfinite_cost;
    s.best_feasible = cost.constraint_names.empty();
    s.best_violation = 0.0;
  } else {
    s.best_violation = record_violation(s.history[static_cast<std::size_t>(s.best_index)], cost.constraint_names.size());
    s.best_feasible = s.best_violation <= 0.0;
  }
  return std::move(state.summary);
}

}  // namespace smctune
