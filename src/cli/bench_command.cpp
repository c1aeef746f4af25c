// smctune bench [--json] [--min-time SECONDS] [--batch-width W]
// Times one simulation of the paper scenario (cart-pendulum, PDPRL, standard observer,
// z' neglected, d = 0.2 sin t, 10 s, substeps = 1) at Ts = 1e-3 and 1e-4 on one thread,
// and the hand-written loop of cli/tight_loop.cpp on the same model, in the same
// run, interleaved; reports ns per RK4 step, simulations per second and the ratio
// library / tight loop (best of repeated runs, so background load inflates neither).
// Next to them, the batch backend (docs/batch-backend.md): W copies of the same scenario
// in one batch of the widest width this CPU runs (or --batch-width), as simulations per
// second on one core.
// Then evaluates studies/robust-pendulum.toml (--robust-study) with the evaluator at 1
// and 2 threads: simulations per second, the 2-thread speed-up, and the cost of one
// simulation inside the evaluator relative to simulate() of the same scenarios one by
// one (same scenarios, same laws, one thread), all with the scalar backend; and the batch
// backend's evaluator on one thread.
// Ranks: built with MPI, a plain `smctune bench` also measures the evaluator over 2 MPI
// ranks of 1 thread each by running itself as `mpirun -np 2 smctune bench
// --evaluator-only --threads 1 --json` (mpirun from PATH or $SMCTUNE_MPIRUN; as root
// with --allow-run-as-root) and reads that child's figure. Run under mpirun itself
// (`mpirun -np N smctune bench`), it measures the evaluator over those N ranks with
// --threads threads each (default 1) and skips the in-process thread comparison; the
// ranks' figures are of the scalar backend, like the 1-rank figure they are compared with.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <thread>

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "cli/commands.hpp"
#include "evaluate/evaluator.hpp"
#include "evaluate/rank_distribution.hpp"
#include "sim/batch_simulation.hpp"
#include "sim/paper_scenario.hpp"
#include "tight_loop.hpp"

namespace smctune::cli {
namespace {

struct BenchOptions {
  bool json = false;
  double min_time = 1.0;  // seconds spent per configuration and per contender
  std::string robust_study = "studies/robust-pendulum.toml";
  bool evaluator_only = false;  // skip the single-simulation figures
  int threads = 1;              // under mpirun: threads per rank
  int batch_width = 0;          // lanes of the batch figures: 0 = the widest this CPU runs
};


bench::TightLoopParams tight_params(const ClosedLoopSpec& spec) {
  bench::TightLoopParams p;
  p.Ts = spec.options.Ts;
  p.horizon = spec.options.horizon;
  const auto& s = spec.controller.surfaces;
  p.lambda1 = s.lambda1; p.lambda2 = s.lambda2; p.gamma1 = s.gamma1; p.gamma2 = s.gamma2; p.p = s.p; p.phi_s = s.phi_s;
  return p;
}

template <class F>
double best_seconds(F&& f, double min_time) {
  double best = 1e300, total = 0.0;
  int reps = 0;
  while (total < min_time || reps < 3) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, dt);
    total += dt;
    ++reps;
  }
  return best;
}

// The evaluator over a study's default set, all its laws: 1 and 2 threads, and the same
// scenarios through simulate() one at a time. Empty when the study file is missing.
nlohmann::json bench_evaluator_over_ranks(const BenchOptions& o);
nlohmann::json bench_two_ranks_in_child(const BenchOptions& o);

nlohmann::json bench_evaluator(const BenchOptions& o) {
  if (!std::filesystem::exists(o.robust_study)) return nullptr;
  if (rank_count() > 1) return bench_evaluator_over_ranks(o);
  const Study study = load_study(o.robust_study);
  EvaluationInputs inputs = evaluation_inputs(study);
  inputs.backend = {EvaluatorBackend::scalar, 0};
  const Evaluator evaluator(inputs);
  inputs.backend = {EvaluatorBackend::batch, o.batch_width};
  const Evaluator batched(inputs);
  const ScenarioSet& set = evaluator.scenario_set();
  const double sims = static_cast<double>(set.scenarios.size() * study.laws.size());
  volatile double sink = 0.0;
  const auto evaluate_all = [&] {
    for (LawKind law : study.laws) sink = sink + evaluator.evaluate(evaluator.baseline_controller(), law).cost;
  };
  std::vector<ClosedLoopSpec> specs;  // built before timing: simulate() alone is measured
  for (LawKind law : study.laws)
    for (const Scenario& s : set.scenarios) {
      ClosedLoopSpec base;
      base.model = study.plant;  // the evaluator's controller keeps the nominal model
      base.controller = evaluator.baseline_controller();
      base.controller.law = law;
      base.options = evaluator.simulation_options();
      specs.push_back(scenario_closed_loop(std::move(base), s));
    }
  const auto evaluate_all_batched = [&] {
    for (LawKind law : study.laws) sink = sink + batched.evaluate(batched.baseline_controller(), law).cost;
  };
  const auto simulate_all = [&] {
    for (const ClosedLoopSpec& spec : specs) sink = sink + simulate(spec).metrics.settling_time_x1;
  };
  double one = 1e300, two = 1e300, single = 1e300, one_batch = 1e300;
  // Four interleaved rounds, best of each: the machine is shared, and a load burst
  // should not land on one contender only.
  for (int round = 0; round < 4; ++round) {
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      one = std::min(one, best_seconds(evaluate_all, o.min_time / 4));
      single = std::min(single, best_seconds(simulate_all, o.min_time / 4));
      one_batch = std::min(one_batch, best_seconds(evaluate_all_batched, o.min_time / 4));
    }
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
      two = std::min(two, best_seconds(evaluate_all, o.min_time / 4));
    }
  }
  nlohmann::json ranks = bench_two_ranks_in_child(o);
  if (ranks.contains("ranks_simulations_per_second"))
    ranks["speedup_2_ranks"] = ranks["ranks_simulations_per_second"].get<double>() / (sims / one);
  return {{"study", study.name},
          {"scenario_set", set.name},
          {"scenarios", set.scenarios.size()},
          {"laws", study.laws.size()},
          {"simulations_per_evaluation", sims},
          {"ranks_2_threads_1", ranks},
          {"threads_1_simulations_per_second", sims / one},
          {"threads_2_simulations_per_second", sims / two},
          {"speedup_2_threads", one / two},
          {"simulate_one_by_one_simulations_per_second", sims / single},
          {"evaluator_cost_per_simulation_relative_to_simulate", one / single},
          {"batch_backend", std::string(to_string(batched.backend()))},
          {"batch_width", batched.batch_width()},
          {"batch_threads_1_simulations_per_second", sims / one_batch},
          {"batch_speedup_1_thread", one / one_batch},
          {"hardware_threads", std::thread::hardware_concurrency()}};
}

// Under N ranks: the evaluator over every rank, o.threads threads each.
nlohmann::json bench_evaluator_over_ranks(const BenchOptions& o) {
  const Study study = load_study(o.robust_study);
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(o.threads));
  EvaluationInputs inputs = evaluation_inputs(study);
  inputs.backend = {EvaluatorBackend::scalar, 0};  // compared with the scalar 1-rank figure
  const Evaluator evaluator(inputs);
  const ScenarioSet& set = evaluator.scenario_set();
  const double sims = static_cast<double>(set.scenarios.size() * study.laws.size());
  volatile double sink = 0.0;
  const auto evaluate_all = [&] {
    for (LawKind law : study.laws) sink = sink + evaluator.evaluate(evaluator.baseline_controller(), law).cost;
  };
  double best = 1e300;
  for (int round = 0; round < 4; ++round) best = std::min(best, best_seconds(evaluate_all, o.min_time / 4));
  return {{"study", study.name},
          {"scenario_set", set.name},
          {"scenarios", set.scenarios.size()},
          {"laws", study.laws.size()},
          {"simulations_per_evaluation", sims},
          {"ranks", rank_count()},
          {"threads_per_rank", o.threads},
          {"ranks_simulations_per_second", sims / best},
          {"request_bytes", sizeof(std::int64_t) * 3 + sizeof(std::uint64_t) + sizeof(ControllerSpec) + sizeof(LawKind)},
          {"reply_bytes_per_scenario", sizeof(ScenarioOutcome)},
          {"hardware_threads", std::thread::hardware_concurrency()}};
}

std::string shell_word(const std::string& s) {
  std::string quoted = "'";
  for (char c : s) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// `mpirun -np 2 <this program> bench --evaluator-only --threads 1 --json`: its
// evaluation figures, or {"unavailable": reason}.
nlohmann::json bench_two_ranks_in_child(const BenchOptions& o) {
  if (!built_with_mpi()) return {{"unavailable", "built without MPI"}};
  const char* from_env = std::getenv("SMCTUNE_MPIRUN");
  const std::string mpirun = from_env != nullptr && *from_env != '\0' ? from_env : "mpirun";
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {{"unavailable", "cannot find this program: " + error.message()}};
  char min_time[64];
  std::snprintf(min_time, sizeof min_time, "%.17g", o.min_time);
  const std::string command = shell_word(mpirun) + (::geteuid() == 0 ? " --allow-run-as-root" : "") +
                              " --oversubscribe -np 2 " + shell_word(self.string()) +
                              " bench --evaluator-only --threads 1 --json --min-time " + min_time + " --robust-study " +
                              shell_word(o.robust_study) + " 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return {{"unavailable", "cannot run " + mpirun}};
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  const int status = ::pclose(pipe);
  const nlohmann::json child = nlohmann::json::parse(text, nullptr, false);
  if (status != 0 || child.is_discarded() || !child.contains("evaluation") || !child["evaluation"].is_object())
    return {{"unavailable", "`" + mpirun + " -np 2 smctune bench` failed (exit status " + std::to_string(status) + ")"}};
  nlohmann::json figures = child["evaluation"];
  figures["command"] = mpirun + (::geteuid() == 0 ? " --allow-run-as-root" : "") +
                      " --oversubscribe -np 2 smctune bench --evaluator-only --threads 1";
  return figures;
}

// The cost of the reference rig (docs/model.md §8: 4096-count encoder, 0.05 mm cart,
// filtered difference with tau = 5 ms) on the paper scenario at Ts = 1 ms: simulations per
// second without and with it, scalar and batch, interleaved in rounds, best of each. The
// batch twice: the same controller on every lane, and a controller per lane (a
// generation's candidates side by side, docs/batch-backend.md "Lanes across candidates":
// the paper's k2, lambda1, obs_a and tau scaled by 0.8 ... 1.2 across the lanes).
nlohmann::json rig_cost(const BenchOptions& o) {
  volatile double sink = 0.0;
  ClosedLoopSpec ideal = paper_disturbed_scenario(1e-3);
  ClosedLoopSpec rig = ideal;
  rig.options.rig.measurement.x1.resolution = 2.0 * 3.141592653589793 / 4096.0;
  rig.options.rig.measurement.x3.resolution = 5e-5;
  rig.controller.velocity.kind = VelocityEstimate::filtered_difference;
  const int width = resolved_batch_width(o.batch_width);
  nlohmann::json out = {{"scenario", "paper: pdprl + standard observer, d = 0.2 sin t, 10 s, Ts = 1e-3"},
                        {"batch_width", width}};
  for (const auto& [name, spec] : {std::pair<const char*, const ClosedLoopSpec*>{"ideal", &ideal}, {"rig", &rig}}) {
    double scalar = 1e300, batched = 1e300, candidates = 1e300;
    std::optional<ScenarioBatch> batch;
    std::vector<SimulationResult> batch_out(static_cast<std::size_t>(std::max(width, 1)));
    std::vector<ControllerSpec> lane_controllers(static_cast<std::size_t>(std::max(width, 1)), spec->controller);
    for (std::size_t l = 0; l < lane_controllers.size(); ++l) {
      const double f = 0.8 + 0.4 * static_cast<double>(l) / static_cast<double>(std::max<std::size_t>(lane_controllers.size() - 1, 1));
      ControllerSpec& c = lane_controllers[l];
      c.gains.k2 *= f, c.surfaces.lambda1 *= f, c.observer_gains.obs_a *= f, c.velocity.tau *= f;
    }
    if (width > 0)
      batch.emplace(width, std::vector<BatchLane>(static_cast<std::size_t>(width),
                                                  BatchLane{spec->plant, spec->x0, &spec->disturbance}));
    for (int round = 0; round < 3; ++round) {
      scalar = std::min(scalar, best_seconds([&] { sink = sink + simulate(*spec).final_state[0]; }, o.min_time / 6));
      if (batch)
        batched = std::min(batched, best_seconds([&] {
                             simulate_batch(*batch, spec->controller, spec->plant, spec->options, batch_out);
                             sink = sink + batch_out[0].final_state[0];
                           }, o.min_time / 6));
      if (batch)
        candidates = std::min(candidates, best_seconds([&] {
                                simulate_batch(*batch, lane_controllers, spec->plant, spec->options, batch_out);
                                sink = sink + batch_out[0].final_state[0];
                              }, o.min_time / 6));
    }
    out[name] = {{"scalar_simulations_per_second", 1.0 / scalar},
                 {"batch_simulations_per_second", width > 0 ? width / batched : 0.0},
                 {"batch_lane_controllers_simulations_per_second", width > 0 ? width / candidates : 0.0}};
  }
  return out;
}

// The paper scenario at Ts = 1e-3 and 1e-4: the library's scalar path, the tight loop and
// a batch of the same scenario, interleaved in rounds; one JSON row per Ts.
nlohmann::json bench_simulation(const BenchOptions& o) {
  nlohmann::json rows = nlohmann::json::array();
  volatile double sink = 0.0;
  for (double Ts : {1e-3, 1e-4}) {
    const ClosedLoopSpec spec = paper_disturbed_scenario(Ts);
    const bench::TightLoopParams tp = tight_params(spec);
    long steps = 0;
    // The batch: W lanes of the same scenario (every lane does the full work).
    const int width = resolved_batch_width(o.batch_width);
    std::optional<ScenarioBatch> batch;
    std::vector<SimulationResult> batch_out(static_cast<std::size_t>(std::max(width, 1)));
    if (width > 0) {
      const std::vector<BatchLane> lanes(static_cast<std::size_t>(width), BatchLane{spec.plant, spec.x0, &spec.disturbance});
      batch.emplace(width, lanes);
    }
    // Interleave the contenders in rounds so drifts in machine load hit all of them. Each
    // timed unit is `reps` simulations (the batch's width), so the three contenders' units
    // last about as long and "best of" favours none of them on a loaded machine.
    const int reps = std::max(width, 1);
    double lib = 1e300, tight = 1e300, batched = 1e300;
    for (int round = 0; round < 3; ++round) {
      lib = std::min(lib, best_seconds([&] {
                       for (int k = 0; k < reps; ++k) {
                         const auto r = simulate(spec);
                         steps = r.steps;
                         sink = sink + r.final_state[0];
                       }
                     }, o.min_time / 3) / reps);
      tight = std::min(tight, best_seconds([&] {
                         for (int k = 0; k < reps; ++k) sink = sink + bench::tight_loop_simulate(tp).x[0];
                       }, o.min_time / 3) / reps);
      if (batch)
        batched = std::min(batched, best_seconds([&] {
                             simulate_batch(*batch, spec.controller, spec.plant, spec.options, batch_out);
                             sink = sink + batch_out[0].final_state[0];
                           }, o.min_time / 3));
    }
    const double batch_sims = width > 0 ? width / batched : 0.0;
    const double ns_lib = lib * 1e9 / static_cast<double>(steps);
    const double ns_tight = tight * 1e9 / static_cast<double>(steps);
    rows.push_back({{"scenario", "paper: pdprl + standard observer, d = 0.2 sin t, 10 s"},
                    {"Ts", Ts}, {"substeps", 1}, {"steps", steps}, {"threads", 1},
                    {"ns_per_step", ns_lib}, {"simulations_per_second", 1.0 / lib},
                    {"tight_loop_ns_per_step", ns_tight}, {"tight_loop_simulations_per_second", 1.0 / tight},
                    {"ratio_to_tight_loop", lib / tight},
                    {"batch_width", width},
                    {"batch_simulations_per_second", batch_sims},
                    {"batch_speedup_over_scalar", batch_sims * lib},
                    {"batch_speedup_over_tight_loop", batch_sims * tight}});
  }
  return rows;
}

// The table of bench_simulation's rows.
void print_simulation(const nlohmann::json& rows) {
  std::printf("smctune bench: one simulation, one thread (best of repeated runs)\n");
  std::printf("%-8s %8s %12s %12s %14s %14s %8s %14s %9s %9s\n", "Ts", "steps", "ns/step", "sims/s", "tight ns/step",
              "tight sims/s", "ratio", "batch sims/s", "x scalar", "x tight");
  for (const auto& r : rows)
    std::printf("%-8g %8ld %12.1f %12.1f %14.1f %14.1f %8.3f %14.1f %9.2f %9.2f\n", r["Ts"].get<double>(),
                r["steps"].get<long>(), r["ns_per_step"].get<double>(), r["simulations_per_second"].get<double>(),
                r["tight_loop_ns_per_step"].get<double>(), r["tight_loop_simulations_per_second"].get<double>(),
                r["ratio_to_tight_loop"].get<double>(), r["batch_simulations_per_second"].get<double>(),
                r["batch_speedup_over_scalar"].get<double>(), r["batch_speedup_over_tight_loop"].get<double>());
  std::printf("ratio = smctune / tight loop (src/cli/tight_loop.cpp), same model, measured in this run\n");
  std::printf("batch = %d lanes of the same scenario per batch on one core (0: no batch width on this CPU);\n"
              "x scalar, x tight = batch simulations per second over the scalar path's and the tight loop's\n",
              rows.front()["batch_width"].get<int>());
}

// Ideal loop against the reference rig, scalar and batch (rig_cost).
void print_rig(const nlohmann::json& rig) {
  std::printf("\nreference rig in the loop (4096-count encoder, 0.05 mm cart, filtered difference; Ts = 1e-3), "
              "simulations/s on one core:\n");
  std::printf("  %-6s %12s %12s %16s\n", "loop", "scalar", "batch", "batch, per lane");
  for (const char* name : {"ideal", "rig"})
    std::printf("  %-6s %12.1f %12.1f %16.1f\n", name, rig[name]["scalar_simulations_per_second"].get<double>(),
                rig[name]["batch_simulations_per_second"].get<double>(),
                rig[name]["batch_lane_controllers_simulations_per_second"].get<double>());
  std::printf("  rig / ideal: scalar %.2f, batch %.2f\n",
              rig["rig"]["scalar_simulations_per_second"].get<double>() / rig["ideal"]["scalar_simulations_per_second"].get<double>(),
              rig["batch_width"].get<int>() > 0 ? rig["rig"]["batch_simulations_per_second"].get<double>() /
                                                      rig["ideal"]["batch_simulations_per_second"].get<double>()
                                                : 0.0);
  std::printf("  batch, per lane: a controller per lane (a generation's candidates side by side, the paper's\n"
              "  k2, lambda1, obs_a, tau scaled by 0.8 ... 1.2 across the lanes), the same scenario\n");
}

// The evaluator's figures (bench_evaluator): threads, ranks, simulate(), the batch backend.
void print_evaluator(const BenchOptions& o, const nlohmann::json& evaluation) {
  if (evaluation.is_null()) {
    std::printf("\nevaluator: %s not found (run from the source tree or pass --robust-study)\n", o.robust_study.c_str());
    return;
  }
  std::printf("\nsmctune bench: evaluator, %s set '%s' (%zu scenarios x %zu laws, best of repeated runs)\n",
              evaluation["study"].get<std::string>().c_str(), evaluation["scenario_set"].get<std::string>().c_str(),
              evaluation["scenarios"].get<std::size_t>(), evaluation["laws"].get<std::size_t>());
  std::printf("  scalar backend, 1 thread  %10.1f simulations/s\n", evaluation["threads_1_simulations_per_second"].get<double>());
  std::printf("  scalar backend, 2 threads %10.1f simulations/s   speed-up %.2fx (%u hardware threads)\n",
              evaluation["threads_2_simulations_per_second"].get<double>(),
              evaluation["speedup_2_threads"].get<double>(), evaluation["hardware_threads"].get<unsigned>());
  const nlohmann::json& ranks = evaluation["ranks_2_threads_1"];
  std::printf("  1 rank  x 1 thread  %10.1f simulations/s\n", evaluation["threads_1_simulations_per_second"].get<double>());
  if (ranks.contains("ranks_simulations_per_second"))
    std::printf("  2 ranks x 1 thread  %10.1f simulations/s   speed-up %.2fx (child run: %s)\n",
                ranks["ranks_simulations_per_second"].get<double>(), ranks["speedup_2_ranks"].get<double>(),
                ranks["command"].get<std::string>().c_str());
  else
    std::printf("  2 ranks x 1 thread  unavailable: %s\n", ranks.value("unavailable", std::string("?")).c_str());
  std::printf("  simulate()  %10.1f simulations/s   (the same scenarios one by one, 1 thread)\n",
              evaluation["simulate_one_by_one_simulations_per_second"].get<double>());
  std::printf("  cost of one simulation inside the evaluator / one simulate(): %.3f\n",
              evaluation["evaluator_cost_per_simulation_relative_to_simulate"].get<double>());
  std::printf("  batch backend (%s, %d lanes), 1 thread: %10.1f simulations/s   %.2fx the scalar evaluator\n",
              evaluation["batch_backend"].get<std::string>().c_str(), evaluation["batch_width"].get<int>(),
              evaluation["batch_threads_1_simulations_per_second"].get<double>(),
              evaluation["batch_speedup_1_thread"].get<double>());
}

void run_bench(const BenchOptions& o) {
  const nlohmann::json rows = o.evaluator_only ? nlohmann::json::array() : bench_simulation(o);
  const nlohmann::json rig = o.evaluator_only ? nlohmann::json(nullptr) : rig_cost(o);
  const nlohmann::json evaluation = bench_evaluator(o);
  if (o.json) {
    std::cout << nlohmann::json{{"simulation", rows}, {"rig", rig}, {"evaluation", evaluation}}.dump(2) << '\n';
    return;
  }
  if (evaluation.is_object() && evaluation.contains("ranks")) {
    std::printf("smctune bench: evaluator over %d MPI ranks x %d thread(s), %s set '%s' (%zu scenarios x %zu laws)\n",
                evaluation["ranks"].get<int>(), evaluation["threads_per_rank"].get<int>(),
                evaluation["study"].get<std::string>().c_str(), evaluation["scenario_set"].get<std::string>().c_str(),
                evaluation["scenarios"].get<std::size_t>(), evaluation["laws"].get<std::size_t>());
    std::printf("  %10.1f simulations/s (best of repeated runs)\n", evaluation["ranks_simulations_per_second"].get<double>());
    return;
  }
  if (!o.evaluator_only) print_simulation(rows);
  if (rig.is_object()) print_rig(rig);
  print_evaluator(o, evaluation);
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "time the simulator against a hand-written loop");
  cmd->add_flag("--json", options->json, "print one JSON document on stdout");
  cmd->add_option("--min-time", options->min_time, "seconds of timing per configuration")->check(CLI::PositiveNumber);
  cmd->add_option("--robust-study", options->robust_study, "study whose default scenario set the evaluator bench runs");
  cmd->add_flag("--evaluator-only", options->evaluator_only, "only the evaluator figures (no single-simulation timing)");
  cmd->add_option("--threads", options->threads, "under mpirun: threads per rank (default 1)")->check(CLI::PositiveNumber);
  cmd->add_option("--batch-width", options->batch_width,
                  "lanes of the batch figures: 0 (default) the widest this CPU runs (the evaluator figure: "
                  "the evaluator's own choice), or 16, 8, 4, 2")
      ->check(CLI::IsMember({0, 2, 4, 8, 16}));
  cmd->callback([options] { run_bench(*options); });
}

}  // namespace smctune::cli
