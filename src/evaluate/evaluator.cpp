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
#include <tbb/task_group.h>

#include "evaluate/byte_wire.hpp"
#include "evaluate/rank_distribution.hpp"
#include "objectives/failure_penalty.hpp"
#include "sim/batch_simulation.hpp"
#include "sim/plant_registry.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

// Requests of the rank protocol (evaluate/rank_distribution.hpp).
constexpr char kSetUpRequest = 'S';    // {id, nominal, backend, per-scenario options, plant, x0, terms}
constexpr char kReleaseRequest = 'R';   // {id}
constexpr char kWidthsRequest = 'W';    // {} -> the batch widths this rank's CPU runs
// {id, cores, controllers (their law set)}; units: the generation's (Impl::generation_units, the
// same list on every rank), each claimed by one rank; the reply: per claimed unit its
// index, then its outcome slots in the unit's order.
constexpr char kEvaluateManyRequest = 'M';

static_assert(std::is_trivially_copyable_v<ScenarioOutcome>);
static_assert(std::is_trivially_copyable_v<ControllerSpec>);
static_assert(std::is_trivially_copyable_v<SimulationOptions>);
static_assert(std::is_trivially_copyable_v<BackendOptions>);

std::uint64_t g_next_rank_id = 1;  // rank 0 only; used under the exchange's serialisation

std::string widths_reply() {
  ByteWriter w;
  w.put_vector(available_batch_widths());
  return w.take();
}

// Several ranks, the batch width left to the machines (0): the widest width every rank
// runs, asked of the ranks once per run (0 when they share none: the scalar path). Every
// rank must build the same units; widths 8 and 4 give the same bits
// (docs/batch-backend.md), so a cluster of AVX-512 and AVX2 nodes runs at 4 with the
// bits of 8.
int common_batch_width() {
  static const int width = [] {
    std::vector<int> common = available_batch_widths();  // widest first
    for (const std::string& reply : exchange_with_ranks(kWidthsRequest, {}, widths_reply)) {
      ByteReader r(reply);
      const auto theirs = r.get_vector<int>();
      r.finish();
      std::erase_if(common, [&](int w) { return std::find(theirs.begin(), theirs.end(), w) == theirs.end(); });
    }
    return common.empty() ? 0 : common.front();
  }();
  return width;
}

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
  bool ideal_loop = false;           // EvaluationInputs::ideal_loop

  // The work units of one controller over the set, built once: a unit is one batch of
  // the batch backend (docs/batch-backend.md: scenarios that share Ts, the plant type and
  // the rig, `width` lanes at a time, at width 16 a group's rest 8 at a time: build_units),
  // one scenario whose disturbance does not fit a lane,
  // or, with the scalar backend, one scenario. unit_scenarios[k]: the scenario ids of unit
  // k, in lane order; every scenario is in exactly one unit. Every rank builds the same
  // units (same scenarios, same width), so a unit's index names the same work anywhere.
  int width = 0;  // 0: scalar backend
  std::vector<ScenarioBatch> batches;                   // units 0 .. batches.size() - 1
  std::vector<std::vector<std::size_t>> unit_scenarios;  // every unit

  // Lanes across candidates (a generation, run_many). A batch unit of r < W scenarios
  // (W its lanes) leaves W - r lanes idle in each of the m candidates' runs of it (a
  // one-scenario study: 7 of 8). When the m candidates share what a batch shares
  // (lanes_can_share_batch: they differ in tunable parameters only) each of its scenarios
  // runs instead R = partial_width() candidates at a time, on a batch whose every lane is
  // that scenario (replicas[p], scenario replica_scenario[p]): the m candidates cut into c
  // balanced chunks, c = max(ceil(m / R), min(m, P)) for P cores (threads times ranks), so
  // that no core that had a unit before is left without one; r c batches instead of m,
  // done where that is fewer. A lane's result depends only on its own scenario and
  // controller (sim/batch_simulation.hpp), so every slot is the bits of the candidate's
  // own run whatever the chunks (P only changes the speed).
  static constexpr std::size_t no_replica = static_cast<std::size_t>(-1);
  // The width of partial batches: a group's rest after its full batches, and the replicas
  // (a chunk of a generation rarely fills 16 lanes). At most 8, whose bits are 16's.
  int partial_width() const { return std::min(width, 8); }
  std::vector<ScenarioBatch> replicas;
  std::vector<std::size_t> replica_scenario;
  std::vector<std::size_t> first_replica;  // per batch unit: its first scenario's replica (no_replica: full unit)

  // One unit of a generation: a candidate's unit, or one replica with up to
  // partial_width() consecutive candidates (packed).
  struct GenerationUnit {
    std::size_t index = 0;       // not packed: the unit k; packed: the replica p
    std::size_t candidate = 0;   // the first candidate
    std::size_t candidates = 1;  // how many (1 unless packed)
    bool packed = false;
  };

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() { release_on_ranks(); }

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

  // Unit k with the controller `c` (its law set): out[l] receives unit_scenarios[k][l].
  void run_unit(const ControllerSpec& c, std::size_t k, std::span<ScenarioOutcome> out) const {
    const std::vector<std::size_t>& members = unit_scenarios[k];
    if (k >= batches.size()) {
      run_one(c, members.front(), out[0]);
      return;
    }
    std::array<SimulationResult, max_batch_width> results;  // widest batch; no allocation (no trajectory)
    const SimulationOptions& o = options[members.front()];  // shared by the batch (same Ts)
    simulate_batch(batches[k], c, nominal, o, std::span<SimulationResult>(results.data(), members.size()));
    for (std::size_t lane = 0; lane < members.size(); ++lane) finish_slot(results[lane], o, out[lane]);
  }

  // The units of a generation of controllers cs (law set) for `cores` cores, the same list
  // on every rank (rank 0 sends its `cores`): the candidates' own units in (candidate,
  // unit) order, j * units + k as before, but for the batch units whose scenarios run
  // packed; then the packed ones, scenario by scenario, chunk by chunk.
  std::vector<GenerationUnit> generation_units(const std::vector<ControllerSpec>& cs, std::size_t cores) const {
    const std::size_t m = cs.size(), W = static_cast<std::size_t>(partial_width());
    std::vector<bool> packed(unit_scenarios.size(), false);  // batch units only (scalar ones never are)
    const bool shareable = W > 0 && std::all_of(cs.begin(), cs.end(), [&](const ControllerSpec& c) {
                             return lanes_can_share_batch(cs.front(), c);
                           });
    const std::size_t chunks = shareable ? std::max((m + W - 1) / W, std::min(m, std::max<std::size_t>(cores, 1))) : 0;
    for (std::size_t k = 0; shareable && k < batches.size(); ++k)
      packed[k] = first_replica[k] != no_replica && unit_scenarios[k].size() * chunks < m;
    std::vector<GenerationUnit> units;
    for (std::size_t j = 0; j < m; ++j)
      for (std::size_t k = 0; k < unit_scenarios.size(); ++k)
        if (!packed[k]) units.push_back({k, j, 1, false});
    for (std::size_t k = 0; k < batches.size(); ++k)
      if (packed[k])
        for (std::size_t l = 0; l < unit_scenarios[k].size(); ++l)
          for (std::size_t c = 0; c < chunks; ++c) {  // balanced: chunk sizes differ by at most 1, each <= W
            const std::size_t begin = c * m / chunks, end = (c + 1) * m / chunks;
            units.push_back({first_replica[k] + l, begin, end - begin, true});
          }
    return units;
  }

  // The cores a generation is spread over: this process's threads, times the ranks.
  std::size_t generation_cores() const { return (rank_id == 0 ? 1 : static_cast<std::size_t>(rank_count())) * thread_limit(); }

  // Generation unit g with controllers cs: out[0 .. slot_count(g)) receives its outcomes
  // (not packed: the unit's scenarios in lane order; packed: its candidates in order).
  std::size_t slot_count(const GenerationUnit& g) const {
    return g.packed ? g.candidates : unit_scenarios[g.index].size();
  }
  void run_generation_unit(const std::vector<ControllerSpec>& cs, const GenerationUnit& g,
                           std::span<ScenarioOutcome> out) const {
    if (!g.packed) {
      run_unit(cs[g.candidate], g.index, out);
      return;
    }
    const std::size_t W = static_cast<std::size_t>(partial_width());
    std::array<ControllerSpec, max_batch_width> lanes;  // padding lanes repeat the chunk's first candidate
    for (std::size_t l = 0; l < W; ++l) lanes[l] = cs[g.candidate + (l < g.candidates ? l : 0)];
    std::array<SimulationResult, max_batch_width> results;
    const SimulationOptions& o = options[replica_scenario[g.index]];
    simulate_batch(replicas[g.index], std::span<const ControllerSpec>(lanes.data(), W), nominal, o,
                   std::span<SimulationResult>(results.data(), W));
    for (std::size_t j = 0; j < g.candidates; ++j) finish_slot(results[j], o, out[j]);
  }
  // Outcomes of generation unit g into every candidate's slots (slots[j][i]: candidate j, scenario i).
  void place(const GenerationUnit& g, std::span<const ScenarioOutcome> out,
             std::vector<std::vector<ScenarioOutcome>>& slots) const {
    if (g.packed) {
      for (std::size_t j = 0; j < g.candidates; ++j) slots[g.candidate + j][replica_scenario[g.index]] = out[j];
      return;
    }
    const std::vector<std::size_t>& members = unit_scenarios[g.index];
    for (std::size_t l = 0; l < members.size(); ++l) slots[g.candidate][members[l]] = out[l];
  }

  // Unit k into the slots of the whole set (slots[i]: scenario i).
  void run_unit_into_set(const ControllerSpec& c, std::size_t k, std::span<ScenarioOutcome> slots) const {
    std::array<ScenarioOutcome, max_batch_width> out;
    const std::vector<std::size_t>& members = unit_scenarios[k];
    run_unit(c, k, std::span(out.data(), members.size()));
    for (std::size_t l = 0; l < members.size(); ++l) slots[members[l]] = out[l];
  }

  // Every unit of the set in this process with `c` (its law set, with_law), one TBB task
  // each (the finest load balance: runs differ in cost, noise terms, early failures);
  // slots[i] receives scenario i.
  void run_set(const ControllerSpec& c, std::span<ScenarioOutcome> slots) const {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, unit_scenarios.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t k = range.begin(); k != range.end(); ++k) run_unit_into_set(c, k, slots);
        },
        tbb::simple_partitioner());
  }

  static ControllerSpec with_law(const ControllerSpec& c, LawKind law) {
    ControllerSpec spec = c;  // once per evaluation: the backends read the law from it
    spec.law = law;
    return spec;
  }

  // Chooses the width (`requested`: 0 = the widest this CPU runs; none available: the
  // scalar path) and groups the scenarios into units: by (Ts, plant type, rig) in order of
  // first appearance; inside a group by the disturbance's term counts (stable: ties keep
  // id order), so a batch's lanes pay for about the same number of sines; then `width` at
  // a time; the scenarios no lane holds after them, one unit each. A lane's result does
  // not depend on its batch, so this order is only for speed.
  void build_units(const BackendOptions& requested) {
    width = requested.backend == EvaluatorBackend::batch ? resolved_batch_width(requested.batch_width) : 0;
    if (width <= 0) {
      width = 0;
      for (std::size_t i = 0; i < set.scenarios.size(); ++i) unit_scenarios.push_back({i});
      return;
    }
    if (width > static_cast<int>(max_batch_width))  // the slot arrays hold max_batch_width
      throw std::logic_error("evaluator: batch widths above " + std::to_string(max_batch_width) + " lanes are not supported");
    std::vector<std::size_t> order, scalar_only;
    std::vector<std::size_t> group_of(set.scenarios.size());
    std::vector<std::tuple<double, std::uint32_t, RigSettings>> groups;
    for (std::size_t i = 0; i < set.scenarios.size(); ++i) {
      if (!fits_batch_lane(disturbances[i])) {
        scalar_only.push_back(i);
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
    // Width 16 (two AVX-512 registers per lane type, docs/batch-backend.md "Two registers
    // per lane type") costs about 1.9 times a batch of 8 whatever its lanes hold, so only a
    // group's full sixteens run at 16; the rest of the group, and the replicas of the
    // packed generations, run at 8 (partial_width): the same bits at either width.
    std::vector<BatchLane> lanes;
    for (std::size_t start = 0; start < order.size();) {
      std::size_t group_end = start;
      while (group_end < order.size() && group_of[order[group_end]] == group_of[order[start]]) ++group_end;
      const int w = group_end - start >= static_cast<std::size_t>(width) ? width : partial_width();
      const std::size_t end = std::min(group_end, start + static_cast<std::size_t>(w));
      lanes.clear();
      std::vector<std::size_t> members(order.begin() + static_cast<std::ptrdiff_t>(start),
                                       order.begin() + static_cast<std::ptrdiff_t>(end));
      for (std::size_t i : members)
        lanes.push_back({set.scenarios[i].plant, set.scenarios[i].x0, &disturbances[i], options[i].measurement_stream});
      batches.emplace_back(w, lanes);
      first_replica.push_back(no_replica);
      if (members.size() < static_cast<std::size_t>(w)) {  // a partial batch: its scenarios' replicas
        first_replica.back() = replicas.size();
        for (std::size_t l = 0; l < members.size(); ++l) {
          replicas.emplace_back(partial_width(), std::vector<BatchLane>(static_cast<std::size_t>(partial_width()), lanes[l]));
          replica_scenario.push_back(members[l]);
        }
      }
      unit_scenarios.push_back(std::move(members));
      start = end;
    }
    for (std::size_t i : scalar_only) unit_scenarios.push_back({i});
  }

  // The controller as the set runs it: the ideal loop measures x exactly.
  ControllerSpec as_run(const ControllerSpec& given) const {
    ControllerSpec c = given;
    if (ideal_loop) c.velocity.kind = VelocityEstimate::exact;
    return c;
  }

  // Every scenario's slot, in scenario order: in one process one TBB task per unit; with
  // several ranks as a generation of one (run_many).
  std::vector<ScenarioOutcome> run(const ControllerSpec& given, LawKind law) const {
    if (rank_id != 0) return std::move(run_many({given}, law).front());
    std::vector<ScenarioOutcome> slots(set.scenarios.size());
    run_set(with_law(as_run(given), law), slots);
    return slots;
  }

  // The units this rank claims, until none is left, for controllers cs (law set): one
  // claiming loop per thread, so a thread that finishes its chunk claims the next while
  // the others compute. The reply: per unit its index, then its outcome slots.
  std::string run_claimed(const std::vector<ControllerSpec>& cs, std::size_t cores, UnitClaims& claims) const {
    const std::vector<GenerationUnit> units = generation_units(cs, cores);
    const std::size_t loops = thread_limit();
    std::vector<ByteWriter> parts(loops);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, loops, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          // A thread stops claiming once another has failed (its exception cancels the
          // loop): the rank's reply is then the error, and its last claims were in vain.
          for (std::size_t p = range.begin(); p != range.end(); ++p)
            for (UnitRange claimed = claims.claim(); !claimed.empty() && !tbb::is_current_task_group_canceling();
                 claimed = claims.claim())
              for (std::size_t u = claimed.begin; u != claimed.end; ++u) {
                if (u >= units.size()) throw std::runtime_error("rank message: unit outside the request");
                std::array<ScenarioOutcome, max_batch_width> out;
                const std::span<ScenarioOutcome> slots(out.data(), slot_count(units[u]));
                run_generation_unit(cs, units[u], slots);
                parts[p].put<std::uint64_t>(u);
                for (const ScenarioOutcome& o : slots) parts[p].put(o);
                claims.between_units();
              }
        },
        tbb::simple_partitioner());
    std::string reply;
    for (ByteWriter& part : parts) reply += part.take();
    return reply;
  }

  // Every candidate's slots, in scenario order (evaluate_many): the generation's units
  // (generation_units: the candidates' units, lanes across candidates where that runs
  // fewer batches) as one pool, in one process one TBB task each; with several ranks one
  // exchange whose units every rank claims while it runs (evaluate/rank_distribution.hpp),
  // placed by rank 0 by unit index. Slot i of candidate j is the same bits as
  // run(cs[j], law)'s slot i, whichever rank, thread or lane ran it.
  // The controllers of a generation as the set runs them, with their law set.
  std::vector<ControllerSpec> generation_controllers(const std::vector<ControllerSpec>& given, LawKind law) const {
    std::vector<ControllerSpec> cs;
    for (const ControllerSpec& c : given) cs.push_back(with_law(as_run(c), law));
    return cs;
  }

  std::vector<std::vector<ScenarioOutcome>> run_many(const std::vector<ControllerSpec>& given, LawKind law) const {
    const std::vector<ControllerSpec> cs = generation_controllers(given, law);
    const std::size_t n = set.scenarios.size(), m = cs.size();
    const std::size_t cores = generation_cores();
    const std::vector<GenerationUnit> units = generation_units(cs, cores);
    std::vector<std::vector<ScenarioOutcome>> slots(m, std::vector<ScenarioOutcome>(n));
    if (rank_id == 0) {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, units.size(), 1),
          [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t u = r.begin(); u != r.end(); ++u) {
              std::array<ScenarioOutcome, max_batch_width> out;
              const std::span<ScenarioOutcome> unit_slots(out.data(), slot_count(units[u]));
              run_generation_unit(cs, units[u], unit_slots);
              place(units[u], unit_slots, slots);
            }
          },
          tbb::simple_partitioner());
      return slots;
    }
    ByteWriter request;
    request.put(rank_id);
    request.put<std::uint64_t>(cores);
    request.put_vector(cs);
    const std::vector<std::string> replies = exchange_with_claims(
        kEvaluateManyRequest, request.take(), units.size(),
        [&](UnitClaims& claims) { return run_claimed(cs, cores, claims); });
    std::vector<bool> placed(units.size(), false);
    for (std::size_t r = 0; r < replies.size(); ++r) {
      const auto refuse = [&](const std::string& what) {
        throw RankError("rank " + std::to_string(r) + " of " + std::to_string(replies.size()) + ": " + what);
      };
      ByteReader reply(replies[r]);
      while (!reply.at_end()) {
        const auto u = reply.get<std::uint64_t>();
        if (u >= placed.size() || placed[u]) refuse("unit " + std::to_string(u) + " unknown or returned twice");
        placed[u] = true;
        std::array<ScenarioOutcome, max_batch_width> out;
        const std::span<ScenarioOutcome> unit_slots(out.data(), slot_count(units[u]));
        for (ScenarioOutcome& o : unit_slots) o = reply.get<ScenarioOutcome>();
        place(units[u], unit_slots, slots);
      }
    }
    if (std::find(placed.begin(), placed.end(), false) != placed.end())
      throw RankError("evaluator: a unit of the generation came back from no rank");
    return slots;
  }

  // Rank 0 of several: gives every worker a copy of what run_unit needs (the resolved
  // scenarios, their options and disturbances, the nominal model), before any run.
  void share_with_ranks() {
    if (rank_count() == 1 || this_rank() != 0) return;
    ByteWriter w;
    const std::uint64_t id = g_next_rank_id++;
    w.put(id);
    w.put(nominal);
    // The width rank 0 resolved (0 asked: the widest every rank runs, common_batch_width),
    // not the one asked for: every rank must build the same units. A worker whose CPU
    // cannot run an explicit --batch-width refuses the set up.
    w.put(BackendOptions{width > 0 ? EvaluatorBackend::batch : EvaluatorBackend::scalar, width});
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

  // A worker's copy, from share_with_ranks()'s message: only what run_unit reads.
  static std::unique_ptr<Impl> from_setup(ByteReader& r, std::uint64_t& id) {
    auto m = std::make_unique<Impl>();
    id = r.get<std::uint64_t>();
    m->nominal = r.get<PlantParams>();
    const auto backend = r.get<BackendOptions>();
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
    if (backend.backend == EvaluatorBackend::batch && !batch_width_available(backend.batch_width))
      throw std::runtime_error("batch width " + std::to_string(backend.batch_width) +
                               " (rank 0's) is not available on this rank's CPU; give every rank a width all of "
                               "them run (--batch-width 4: AVX2, 2: SSE2) or --backend scalar");
    m->build_units(backend);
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
  // The width left to the evaluator (0): the widest this CPU runs, or with several ranks
  // the widest every rank runs (common_batch_width); then 16 only for a set of at least two
  // full batches of 16 per core (threads times ranks), since a batch of 16 costs about 1.9
  // batches of 8 and fewer batches than cores leave cores idle: 8 otherwise. 16 and 8 give
  // the same bits, so the choice changes the speed only.
  BackendOptions backend = inputs.backend;
  if (backend.backend == EvaluatorBackend::batch && backend.batch_width == 0) {
    int widest = rank_count() > 1 ? common_batch_width() : native_batch_width();
    const std::size_t cores = static_cast<std::size_t>(rank_count()) * thread_limit();
    if (widest == 16 && m.set.scenarios.size() < 2 * 16 * cores) widest = 8;
    backend = widest > 0 ? BackendOptions{EvaluatorBackend::batch, widest} : BackendOptions{EvaluatorBackend::scalar, 0};
  }
  m.build_units(backend);
  m.share_with_ranks();  // before the baseline runs below, which are distributed too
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

std::size_t Evaluator::generation_run_count(const std::vector<ControllerSpec>& controllers, LawKind law) const {
  return impl_->generation_units(impl_->generation_controllers(controllers, law), impl_->generation_cores()).size();
}

Evaluation Evaluator::evaluate_baseline(LawKind law) const {
  if (auto it = impl_->baseline_evaluations.find(law); it != impl_->baseline_evaluations.end()) return it->second;
  return impl_->evaluate(impl_->baseline, law);
}

int Evaluator::serve_ranks(RankSession& session) {
  std::map<std::uint64_t, std::unique_ptr<Impl>> copies;  // by rank 0's id
  return session.serve([&copies](char kind, std::string_view payload, UnitClaims& claims) -> std::string {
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
      case kEvaluateManyRequest: {
        const Impl& m = copy_of(r.get<std::uint64_t>());
        const auto cores = r.get<std::uint64_t>();
        const auto cs = r.get_vector<ControllerSpec>();
        r.finish();
        return m.run_claimed(cs, static_cast<std::size_t>(cores), claims);
      }
      case kWidthsRequest: {
        r.finish();
        return widths_reply();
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
