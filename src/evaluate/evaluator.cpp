#include "evaluate/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <span>
#include <stdexcept>
#include <tuple>
#include <type_traits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include "evaluate/byte_wire.hpp"
#include "evaluate/rank_distribution.hpp"
#include "objectives/failure_penalty.hpp"
#include "sim/batch_simulation.hpp"
#include "sim/plant_registry.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

// Requests of the rank protocol (evaluate/rank_distribution.hpp).
constexpr char kSetUpRequest = 'S';    // {id, nominal, per-scenario options, per-scenario plant, x0, terms}
constexpr char kEvaluateRequest = 'E';  // {id, controller, law} -> the rank's block of outcome slots
constexpr char kReleaseRequest = 'R';   // {id}
constexpr char kEvaluateManyRequest = 'M';  // {id, law, split, controllers} -> the rank's share of outcome slots

// How evaluate_many spreads m candidates x n scenarios over R ranks: by scenario block
// (every rank its block_of(n, r, R) of every candidate) when n >= 8 R, where the blocks
// balance as one evaluation's do, or when m < R (whole candidates would leave ranks
// idle); else by candidate (rank r runs candidates block_of(m, r, R) over all n
// scenarios): a set of few scenarios has too little to split.
enum class ManySplit : std::uint8_t { by_scenario, by_candidate };

// One piece of a rank's share: candidate j over the scenarios of `block`.
struct SharePiece {
  std::size_t candidate = 0;
  ScenarioBlock block;
};

std::vector<SharePiece> share_of(ManySplit split, std::size_t m, std::size_t n, int rank, int ranks) {
  std::vector<SharePiece> pieces;
  if (split == ManySplit::by_scenario) {
    for (std::size_t j = 0; j < m; ++j) pieces.push_back({j, block_of(n, rank, ranks)});
  } else {
    const ScenarioBlock mine = block_of(m, rank, ranks);
    for (std::size_t j = mine.begin; j < mine.end; ++j) pieces.push_back({j, {0, n}});
  }
  return pieces;
}

// The outcome slots a share fills: the sum of its pieces' blocks.
std::size_t slots_of(const std::vector<SharePiece>& pieces) {
  std::size_t size = 0;
  for (const SharePiece& piece : pieces) size += piece.block.size();
  return size;
}

static_assert(std::is_trivially_copyable_v<ScenarioOutcome>);
static_assert(std::is_trivially_copyable_v<ControllerSpec>);
static_assert(std::is_trivially_copyable_v<SimulationOptions>);
static_assert(std::is_trivially_copyable_v<BackendOptions>);

std::uint64_t g_next_rank_id = 1;  // rank 0 only; used under the exchange's serialisation

}  // namespace

std::string_view to_string(EvaluatorBackend backend) {
  return backend == EvaluatorBackend::batch ? "batch" : "scalar";
}

struct Evaluator::Impl {
  ScenarioSet set;
  std::vector<Disturbance> disturbances;     // one per scenario, built once (no allocation later)
  std::vector<SimulationOptions> options;    // one per scenario (its Ts)
  PlantParams nominal;                       // the study's plant: what the controller assumes
  SimulationOptions shared_options;
  ControllerSpec baseline;
  ObjectiveSpec objective;
  std::map<LawKind, std::vector<double>> baseline_aggregates;  // A_j of the study's gains, per law
  std::map<LawKind, Evaluation> baseline_evaluations;          // computed for the scales, kept
  std::uint64_t rank_id = 0;  // rank 0 of several: this evaluator's copy on the workers (0: none)
  BackendOptions requested_backend;  // as asked for (what the workers are told)
  bool ideal_loop = false;           // EvaluationInputs::ideal_loop

  // Batch backend (docs/batch-backend.md): a block of scenarios grouped once into
  // batches of `width` lanes that share Ts and the plant type; scenarios whose
  // disturbance does not fit a lane run on the scalar path (scalar_only). `own`: this
  // process's block (every scenario in one process, block_of(n, rank, ranks) with
  // several ranks); `whole`: every scenario, also built with several ranks, for the
  // candidates a rank runs whole in evaluate_many.
  struct BatchLayout {
    ScenarioBlock block{0, 0};
    std::vector<ScenarioBatch> batches;
    std::vector<std::vector<std::size_t>> members;  // scenario ids of batch b's lanes
    std::vector<std::size_t> scalar_only;
  };
  int width = 0;  // 0: scalar backend
  BatchLayout own, whole;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() { release_on_ranks(); }

  // Runs the scenarios of `block` with the controller `c` (its law set); slots[i -
  // block.begin] receives scenario i. The plant type is fixed by the study; its
  // parameters vary.
  void run_all(const ControllerSpec& c, ScenarioBlock block, std::span<ScenarioOutcome> slots) const {
    // One scenario per task (each is ~1-3 ms of work): the finest load balance, since
    // scenarios differ in cost (noise terms, early failures).
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(block.begin, block.end, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) run_one(c, i, slots[i - block.begin]);
        },
        tbb::simple_partitioner());
  }

  // The scenario perturbs the true plant; the controller keeps the nominal model, so the
  // mismatch is part of the lumped disturbance the observer must estimate. The plant
  // type's scalar kernel (sim/plant_registry.hpp) composes the loop statically.
  void run_one(const ControllerSpec& c, std::size_t i, ScenarioOutcome& slot) const {
    const Scenario& scenario = set.scenarios[i];
    const SimulationOptions& o = options[i];
    const SimulationResult r = registered_plant(scenario.plant.type)
                                   .simulate(scenario.plant, nominal, c, disturbances[i], scenario.x0, o, nullptr);
    finish_slot(r, o, slot);
  }

  static void finish_slot(const SimulationResult& r, const SimulationOptions& o, ScenarioOutcome& slot) {
    slot.status = r.status;
    slot.t_end = r.t_end;
    slot.failed = r.status != SimulationStatus::completed;
    const ClosedLoopMetrics m =
        slot.failed ? penalise_failure(r.metrics, FailureContext{o.horizon, o.fall_limit, r.t_end, o.Ts})
                    : clamp_to_finite(r.metrics);
    slot.values = objective_values(m);
  }

  // One batch of `layout`: its lanes' slots (slots[i - layout.block.begin] for scenario i).
  // c: the controller with its law set (run_block).
  void run_batch(const ControllerSpec& c, const BatchLayout& layout, std::size_t b, std::span<ScenarioOutcome> slots) const {
    const std::vector<std::size_t>& members = layout.members[b];
    std::array<SimulationResult, 8> results;  // widest batch; no allocation (no trajectory)
    const SimulationOptions& o = options[members.front()];  // shared by the batch (same Ts)
    simulate_batch(layout.batches[b], c, nominal, o, std::span<SimulationResult>(results.data(), members.size()));
    for (std::size_t lane = 0; lane < members.size(); ++lane)
      finish_slot(results[lane], o, slots[members[lane] - layout.block.begin]);
  }

  // The batch backend over `block` (own's or whole's): one task per batch plus one per
  // scalar_only scenario, the finest load balance (runs differ in cost: noise terms,
  // early failures).
  void run_batches(const ControllerSpec& c, ScenarioBlock block, std::span<ScenarioOutcome> slots) const {
    const auto is = [&](const BatchLayout& l) { return l.block.begin == block.begin && l.block.end == block.end; };
    if (!is(own) && !is(whole)) throw std::logic_error("evaluator: batches were built for another block of scenarios");
    const BatchLayout& layout = is(own) ? own : whole;
    const std::size_t tasks = layout.batches.size() + layout.scalar_only.size();
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, tasks, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t k = range.begin(); k != range.end(); ++k) {
            if (k < layout.batches.size()) {
              run_batch(c, layout, k, slots);
              continue;
            }
            const std::size_t i = layout.scalar_only[k - layout.batches.size()];
            run_one(c, i, slots[i - block.begin]);
          }
        },
        tbb::simple_partitioner());
  }

  // The slots of the scenarios in `block` (slots[i - block.begin]: scenario i).
  void run_block(const ControllerSpec& c, LawKind law, ScenarioBlock block, std::span<ScenarioOutcome> slots) const {
    ControllerSpec spec = c;  // once per evaluation: the backends read the law from it
    spec.law = law;
    if (width > 0) run_batches(spec, block, slots);
    else run_all(spec, block, slots);
  }

  // Chooses the width (`requested`: 0 = the widest this CPU runs; none available: the
  // scalar path) and groups the scenarios of `block` into batches: by (Ts, plant type, rig)
  // in order of first appearance; inside a group by the disturbance's term counts
  // (stable: ties keep id order), so a batch's lanes pay for about the same number of
  // sines; then `width` at a time. A lane's result does not depend on its batch, so
  // this order is only for speed.
  void build_batches(const BackendOptions& requested, ScenarioBlock block) {
    if (requested.backend != EvaluatorBackend::batch) return;
    const int w = resolved_batch_width(requested.batch_width);
    if (w <= 0) return;
    width = w;
    own = layout_of(block);
    if (rank_count() > 1) whole = layout_of({0, set.scenarios.size()});
  }

  BatchLayout layout_of(ScenarioBlock block) const {
    BatchLayout layout;
    layout.block = block;
    const int w = width;
    std::vector<std::size_t> order;
    std::vector<std::size_t> group_of(set.scenarios.size());
    std::vector<std::tuple<double, std::uint32_t, RigSettings>> groups;
    for (std::size_t i = block.begin; i < block.end; ++i) {
      if (!fits_batch_lane(disturbances[i])) {
        layout.scalar_only.push_back(i);
        continue;
      }
      const std::tuple<double, std::uint32_t, RigSettings> key{set.scenarios[i].Ts, set.scenarios[i].plant.type, options[i].rig};
      const auto it = std::find(groups.begin(), groups.end(), key);
      group_of[i] = static_cast<std::size_t>(it - groups.begin());
      if (it == groups.end()) groups.push_back(key);
      order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const auto key = [&](std::size_t i) {
        return std::tuple(group_of[i], disturbances[i].sines().size(), disturbances[i].steps().size());
      };
      return key(a) < key(b);
    });
    std::vector<BatchLane> lanes;
    for (std::size_t start = 0; start < order.size();) {
      std::size_t end = start;
      while (end < order.size() && end - start < static_cast<std::size_t>(w) &&
             group_of[order[end]] == group_of[order[start]])
        ++end;
      lanes.clear();
      std::vector<std::size_t> members(order.begin() + static_cast<std::ptrdiff_t>(start),
                                       order.begin() + static_cast<std::ptrdiff_t>(end));
      for (std::size_t i : members)
        lanes.push_back({set.scenarios[i].plant, set.scenarios[i].x0, &disturbances[i], options[i].measurement_stream});
      layout.batches.emplace_back(w, lanes);
      layout.members.push_back(std::move(members));
      start = end;
    }
    return layout;
  }

  // Every scenario's slot, in scenario order. With several ranks each computes its
  // contiguous block (block_of) and rank 0 places the replies by block: slot i is
  // scenario i's outcome whichever rank ran it, so every reduction after this sees the
  // same values in the same order as one process.
  // The controller as the set runs it: the ideal loop measures x exactly.
  ControllerSpec as_run(const ControllerSpec& given) const {
    ControllerSpec c = given;
    if (ideal_loop) c.velocity.kind = VelocityEstimate::exact;
    return c;
  }

  std::vector<ScenarioOutcome> run(const ControllerSpec& given, LawKind law) const {
    const ControllerSpec c = as_run(given);
    const std::size_t n = set.scenarios.size();
    std::vector<ScenarioOutcome> slots(n);
    if (rank_id == 0) {
      run_block(c, law, {0, n}, slots);
      return slots;
    }
    ByteWriter request;
    request.put(rank_id);
    request.put(c);
    request.put(law);
    const int ranks = rank_count();
    const std::vector<std::string> replies = exchange_with_ranks(kEvaluateRequest, request.take(), [&] {
      const ScenarioBlock mine = block_of(n, 0, ranks);
      run_block(c, law, mine, std::span(slots).subspan(mine.begin, mine.size()));
      return std::string();
    });
    for (int r = 1; r < ranks; ++r) {
      const ScenarioBlock block = block_of(n, r, ranks);
      ByteReader reply(replies[static_cast<std::size_t>(r)]);
      const auto outcomes = reply.get_vector<ScenarioOutcome>();
      reply.finish();
      if (outcomes.size() != block.size())
        throw RankError("rank " + std::to_string(r) + " returned " + std::to_string(outcomes.size()) +
                        " outcomes for a block of " + std::to_string(block.size()));
      std::copy(outcomes.begin(), outcomes.end(), slots.begin() + static_cast<std::ptrdiff_t>(block.begin));
    }
    return slots;
  }

  // The pieces of a share (share_of), all in one pool of TBB tasks; piece p's outcomes go
  // to out[offset_p ...], offset_p the sizes of the pieces before it.
  void run_share(const std::vector<ControllerSpec>& cs, LawKind law, const std::vector<SharePiece>& pieces,
                 std::span<ScenarioOutcome> out) const {
    std::vector<std::size_t> offset(pieces.size() + 1, 0);
    for (std::size_t p = 0; p < pieces.size(); ++p) offset[p + 1] = offset[p] + pieces[p].block.size();
    if (out.size() != offset.back()) throw std::logic_error("evaluator: share and its slots differ in size");
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pieces.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t p = r.begin(); p != r.end(); ++p)
        run_block(cs[pieces[p].candidate], law, pieces[p].block, out.subspan(offset[p], pieces[p].block.size()));
    });
  }

  // Every candidate's slots, in scenario order (evaluate_many): in one process the
  // candidates are tasks whose scenarios are tasks (one pool); with several ranks one
  // exchange, each rank its share (ManySplit), placed by rank 0 piece by piece. Slot i of
  // candidate j is the same bits as run(cs[j], law)'s slot i.
  std::vector<std::vector<ScenarioOutcome>> run_many(const std::vector<ControllerSpec>& given, LawKind law) const {
    std::vector<ControllerSpec> cs;
    for (const ControllerSpec& c : given) cs.push_back(as_run(c));
    const std::size_t n = set.scenarios.size(), m = cs.size();
    std::vector<std::vector<ScenarioOutcome>> slots(m, std::vector<ScenarioOutcome>(n));
    const int ranks = rank_count();
    if (rank_id == 0) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t j = r.begin(); j != r.end(); ++j) run_block(cs[j], law, {0, n}, slots[j]);
      });
      return slots;
    }
    const auto R = static_cast<std::size_t>(ranks);
    const ManySplit split = n >= 8 * R || m < R ? ManySplit::by_scenario : ManySplit::by_candidate;
    ByteWriter request;
    request.put(rank_id);
    request.put(law);
    request.put(split);
    request.put_vector(cs);
    const auto place = [&](int r, const std::vector<ScenarioOutcome>& outcomes) {
      const std::vector<SharePiece> pieces = share_of(split, m, n, r, ranks);
      const std::size_t expected = slots_of(pieces);
      if (outcomes.size() != expected)
        throw RankError("rank " + std::to_string(r) + " returned " + std::to_string(outcomes.size()) +
                        " outcomes for a share of " + std::to_string(expected));
      std::size_t k = 0;
      for (const SharePiece& piece : pieces) {
        std::copy_n(outcomes.begin() + static_cast<std::ptrdiff_t>(k), piece.block.size(),
                    slots[piece.candidate].begin() + static_cast<std::ptrdiff_t>(piece.block.begin));
        k += piece.block.size();
      }
    };
    const std::vector<std::string> replies = exchange_with_ranks(kEvaluateManyRequest, request.take(), [&] {
      const std::vector<SharePiece> pieces = share_of(split, m, n, 0, ranks);
      std::vector<ScenarioOutcome> mine(slots_of(pieces));
      run_share(cs, law, pieces, mine);
      place(0, mine);
      return std::string();
    });
    for (int r = 1; r < ranks; ++r) {
      ByteReader reply(replies[static_cast<std::size_t>(r)]);
      const auto outcomes = reply.get_vector<ScenarioOutcome>();
      reply.finish();
      place(r, outcomes);
    }
    return slots;
  }

  // Rank 0 of several: gives every worker a copy of what run_block needs (the resolved
  // scenarios, their options and disturbances, the nominal model), before any run.
  void share_with_ranks() {
    if (rank_count() == 1 || this_rank() != 0) return;
    ByteWriter w;
    const std::uint64_t id = g_next_rank_id++;
    w.put(id);
    w.put(nominal);
    w.put(requested_backend);
    w.put_vector(options);
    w.put<std::uint64_t>(set.scenarios.size());
    for (const Scenario& s : set.scenarios) {
      w.put(s.plant);
      w.put(s.x0);
      w.put_vector(s.disturbance);
    }
    exchange_with_ranks(kSetUpRequest, w.take(), [] { return std::string(); });
    rank_id = id;
  }

  void release_on_ranks() noexcept {
    if (rank_id == 0) return;
    ByteWriter w;
    w.put(rank_id);
    rank_id = 0;
    try {
      exchange_with_ranks(kReleaseRequest, w.take(), [] { return std::string(); });
    } catch (...) {
      // A worker that cannot drop its copy keeps it until the run ends; nothing to report.
    }
  }

  // A worker's copy, from share_with_ranks()'s message: only what run_block reads.
  static std::unique_ptr<Impl> from_setup(ByteReader& r, std::uint64_t& id) {
    auto m = std::make_unique<Impl>();
    id = r.get<std::uint64_t>();
    m->nominal = r.get<PlantParams>();
    m->requested_backend = r.get<BackendOptions>();
    m->options = r.get_vector<SimulationOptions>();
    const auto n = r.get<std::uint64_t>();
    if (n != m->options.size()) throw std::runtime_error("rank message: scenario and option counts differ");
    m->set.scenarios.resize(static_cast<std::size_t>(n));
    m->disturbances.reserve(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < n; ++i) {
      Scenario& s = m->set.scenarios[i];
      s.id = i;
      s.plant = r.get<PlantParams>();
      s.x0 = r.get<PlantState<double>>();
      s.disturbance = r.get_vector<DisturbanceTerm>();
      s.Ts = m->options[i].Ts;
      m->disturbances.emplace_back(s.disturbance);
    }
    r.finish();
    m->build_batches(m->requested_backend, block_of(m->set.scenarios.size(), this_rank(), rank_count()));
    return m;
  }

  // Reductions in index order, after the parallel part.
  void summarise(Evaluation& e) const {
    const std::size_t n = e.scenarios.size();
    std::vector<double> column(n), scratch;
    scratch.reserve(n);
    e.failures = 0;
    for (const ScenarioOutcome& s : e.scenarios) e.failures += s.failed ? 1 : 0;
    if (e.failures > 0) {  // failed runs score no better than the set's completed ones
      std::vector<ObjectiveValues> values(n);
      for (std::size_t i = 0; i < n; ++i) values[i] = e.scenarios[i].values;
      const std::unique_ptr<bool[]> failed(new bool[n]);
      for (std::size_t i = 0; i < n; ++i) failed[i] = e.scenarios[i].failed;
      apply_failure_floor(values, std::span<const bool>(failed.get(), n));
      for (std::size_t i = 0; i < n; ++i) e.scenarios[i].values = values[i];
    }
    e.Ts_min = INFINITY;
    e.Ts_max = 0.0;
    for (const SimulationOptions& o : options) {
      e.Ts_min = std::min(e.Ts_min, o.Ts);
      e.Ts_max = std::max(e.Ts_max, o.Ts);
    }
    e.success_rate = success_rate(e.failures, n);
    for (std::size_t k = 0; k < objective_count; ++k) {
      for (std::size_t i = 0; i < n; ++i) column[i] = e.scenarios[i].values[k];
      ObjectiveAggregates& a = e.aggregated[k];
      a.mean = mean_of(column);
      a.max = max_of(column);
      a.p90 = percentile_of(column, 90.0, scratch);
      a.cvar90 = cvar_of(column, 0.9, scratch);
    }
    e.term_values.clear();
    for (const CostTerm& t : objective.cost.terms) {
      for (std::size_t i = 0; i < n; ++i) column[i] = e.scenarios[i].values[t.objective];
      e.term_values.push_back(aggregate(column, t.aggregate, scratch));
    }
  }

  bool needs_baseline() const {
    return std::any_of(objective.cost.terms.begin(), objective.cost.terms.end(),
                       [](const CostTerm& t) { return t.scale_is_baseline; });
  }

  std::vector<double> baseline_of(LawKind law) const {
    if (auto it = baseline_aggregates.find(law); it != baseline_aggregates.end()) return it->second;
    Evaluation b;  // not cached (evaluate is const): a law outside the study's list
    b.scenarios = run(baseline, law);
    summarise(b);
    return b.term_values;
  }

  // Scales s_j and the cost J of a summarised evaluation.
  void apply_cost(Evaluation& e) const {
    e.term_scales.clear();
    std::vector<double> base;
    if (needs_baseline()) base = baseline_of(objective.baseline_law.value_or(e.law));
    for (std::size_t j = 0; j < objective.cost.terms.size(); ++j) {
      const CostTerm& t = objective.cost.terms[j];
      double s = t.scale;
      if (t.scale_is_baseline) s = base[j] >= baseline_scale_floor && std::isfinite(base[j]) ? base[j] : 1.0;
      e.term_scales.push_back(s);
    }
    e.cost = weighted_cost(objective.cost, e.term_values, e.term_scales, e.failures, e.scenarios.size());
  }

  Evaluation evaluate(const ControllerSpec& controller, LawKind law) const {
    Evaluation e;
    e.law = law;
    e.scenarios = run(controller, law);
    summarise(e);
    apply_cost(e);
    return e;
  }

  std::vector<Evaluation> evaluate_many(const std::vector<ControllerSpec>& controllers, LawKind law) const {
    std::vector<std::vector<ScenarioOutcome>> slots = run_many(controllers, law);
    std::vector<Evaluation> out(controllers.size());
    for (std::size_t j = 0; j < out.size(); ++j) {
      out[j].law = law;
      out[j].scenarios = std::move(slots[j]);
      summarise(out[j]);
      apply_cost(out[j]);
    }
    return out;
  }
};

Evaluator::Evaluator(const EvaluationInputs& inputs) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.objective = inputs.objective;
  m.ideal_loop = inputs.ideal_loop;
  m.set = resolve_scenario_set(inputs.scenarios, inputs.base, inputs.seed, inputs.scenario_set);
  m.nominal = inputs.base.plant;
  m.baseline = inputs.baseline;
  m.shared_options = inputs.simulation;
  m.shared_options.record_every = 0;  // never store trajectories in an evaluation
  m.shared_options.metrics = m.objective.metrics;
  m.disturbances.reserve(m.set.scenarios.size());
  m.options.reserve(m.set.scenarios.size());
  for (const Scenario& s : m.set.scenarios) {
    m.disturbances.emplace_back(s.disturbance);
    SimulationOptions o = m.shared_options;
    o.Ts = s.Ts;
    o.rig = inputs.ideal_loop ? RigSettings{} : s.rig;
    o.measurement_stream = s.measurement_stream;
    if (auto broken = o.metrics.problem(o.Ts, o.horizon))
      throw StudyError(m.objective.metrics_at + ": key 'objective.metrics." + broken->key + "': rule " + broken->rule +
                       ", got " + broken->got + " in scenario " + std::to_string(s.id));
    m.options.push_back(o);
  }
  m.requested_backend = inputs.backend;
  m.share_with_ranks();  // before the baseline runs below, which are distributed too
  const std::size_t n = m.set.scenarios.size();
  m.build_batches(inputs.backend, m.rank_id == 0 ? ScenarioBlock{0, n} : block_of(n, 0, rank_count()));
  if (m.needs_baseline()) {
    std::vector<LawKind> laws = inputs.laws;
    if (m.objective.baseline_law) laws.insert(laws.begin(), *m.objective.baseline_law);
    for (LawKind law : laws) {
      if (m.baseline_aggregates.contains(law)) continue;
      Evaluation b;
      b.law = law;
      b.scenarios = m.run(m.baseline, law);
      m.summarise(b);
      m.baseline_aggregates[law] = b.term_values;
      m.apply_cost(b);
      m.baseline_evaluations.emplace(law, std::move(b));
    }
  }
}

Evaluator::~Evaluator() = default;
Evaluator::Evaluator(Evaluator&&) noexcept = default;
Evaluator& Evaluator::operator=(Evaluator&&) noexcept = default;

Evaluation Evaluator::evaluate(const ControllerSpec& controller, LawKind law) const {
  return impl_->evaluate(controller, law);
}

std::vector<Evaluation> Evaluator::evaluate_many(const std::vector<ControllerSpec>& controllers, LawKind law) const {
  return impl_->evaluate_many(controllers, law);
}

Evaluation Evaluator::evaluate_baseline(LawKind law) const {
  if (auto it = impl_->baseline_evaluations.find(law); it != impl_->baseline_evaluations.end()) return it->second;
  return impl_->evaluate(impl_->baseline, law);
}

int Evaluator::serve_ranks(RankSession& session) {
  std::map<std::uint64_t, std::unique_ptr<Impl>> copies;  // by rank 0's id
  return session.serve([&copies](char kind, std::string_view payload) -> std::string {
    ByteReader r(payload);
    const auto copy_of = [&copies](std::uint64_t id) -> const Impl& {
      const auto it = copies.find(id);
      if (it == copies.end()) throw std::runtime_error("rank message: unknown evaluator " + std::to_string(id));
      return *it->second;
    };
    switch (kind) {
      case kSetUpRequest: {
        std::uint64_t id = 0;
        auto copy = Impl::from_setup(r, id);
        copies[id] = std::move(copy);
        return {};
      }
      case kEvaluateRequest: {
        const Impl& m = copy_of(r.get<std::uint64_t>());
        const auto c = r.get<ControllerSpec>();
        const auto law = r.get<LawKind>();
        r.finish();
        const ScenarioBlock block = block_of(m.set.scenarios.size(), this_rank(), rank_count());
        std::vector<ScenarioOutcome> slots(block.size());
        m.run_block(c, law, block, slots);
        ByteWriter w;
        w.put_vector(slots);
        return w.take();
      }
      case kEvaluateManyRequest: {
        const Impl& m = copy_of(r.get<std::uint64_t>());
        const auto law = r.get<LawKind>();
        const auto split = r.get<ManySplit>();
        const auto cs = r.get_vector<ControllerSpec>();
        r.finish();
        if (split != ManySplit::by_scenario && split != ManySplit::by_candidate)
          throw std::runtime_error("rank message: unknown split of evaluate_many");
        const std::vector<SharePiece> pieces = share_of(split, cs.size(), m.set.scenarios.size(), this_rank(), rank_count());
        std::vector<ScenarioOutcome> slots(slots_of(pieces));
        m.run_share(cs, law, pieces, slots);
        ByteWriter w;
        w.put_vector(slots);
        return w.take();
      }
      case kReleaseRequest: {
        copies.erase(r.get<std::uint64_t>());
        r.finish();
        return {};
      }
      default: throw std::runtime_error(std::string("rank message: unknown request kind '") + kind + "'");
    }
  });
}

const ScenarioSet& Evaluator::scenario_set() const { return impl_->set; }
const WeightedCost& Evaluator::cost() const { return impl_->objective.cost; }
const ControllerSpec& Evaluator::baseline_controller() const { return impl_->baseline; }
const SimulationOptions& Evaluator::simulation_options() const { return impl_->shared_options; }
EvaluatorBackend Evaluator::backend() const {
  return impl_->width > 0 ? EvaluatorBackend::batch : EvaluatorBackend::scalar;
}
int Evaluator::batch_width() const { return impl_->width; }

}  // namespace smctune
