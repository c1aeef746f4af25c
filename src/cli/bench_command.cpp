// smctune bench [--json] [--min-time SECONDS]
// Times one simulation of the paper scenario (cart-pendulum, PDPRL, standard observer,
// z' neglected, d = 0.2 sin t, 10 s, substeps = 1) at Ts = 1e-3 and 1e-4 on one thread,
// and the hand-written loop of tests/bench/tight_loop.cpp on the same model, in the same
// run, interleaved; reports ns per RK4 step, simulations per second and the ratio
// library / tight loop (best of repeated runs, so background load inflates neither).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "sim/simulation.hpp"
#include "tight_loop.hpp"

namespace smctune::cli {
namespace {

struct BenchOptions {
  bool json = false;
  double min_time = 1.0;  // seconds spent per configuration and per contender
};

ClosedLoopSpec paper_scenario(double Ts) {
  ClosedLoopSpec spec;
  spec.controller.law = LawKind::pdprl;
  spec.controller.observer = ObserverKind::standard;
  spec.controller.zdot = ZdotMode::neglect;
  spec.x0 = {-60.0 * std::numbers::pi / 180.0, 0.0, 0.0, 0.0};
  DisturbanceTerm sine;
  sine.kind = DisturbanceTerm::Kind::sine;
  sine.amplitude = 0.2;
  sine.omega = 1.0;
  spec.disturbance = Disturbance({sine});
  spec.options.Ts = Ts;
  spec.options.substeps = 1;
  spec.options.horizon = 10.0;
  return spec;
}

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

void run_bench(const BenchOptions& o) {
  nlohmann::json rows = nlohmann::json::array();
  volatile double sink = 0.0;
  for (double Ts : {1e-3, 1e-4}) {
    const ClosedLoopSpec spec = paper_scenario(Ts);
    const bench::TightLoopParams tp = tight_params(spec);
    long steps = 0;
    // Interleave the two contenders in rounds so drifts in machine load hit both.
    double lib = 1e300, tight = 1e300;
    for (int round = 0; round < 3; ++round) {
      lib = std::min(lib, best_seconds([&] { const auto r = simulate(spec); steps = r.steps; sink = sink + r.final_state[0]; },
                                       o.min_time / 3));
      tight = std::min(tight, best_seconds([&] { sink = sink + bench::tight_loop_simulate(tp).x[0]; }, o.min_time / 3));
    }
    const double ns_lib = lib * 1e9 / static_cast<double>(steps);
    const double ns_tight = tight * 1e9 / static_cast<double>(steps);
    rows.push_back({{"scenario", "paper: pdprl + standard observer, d = 0.2 sin t, 10 s"},
                    {"Ts", Ts}, {"substeps", 1}, {"steps", steps}, {"threads", 1},
                    {"ns_per_step", ns_lib}, {"simulations_per_second", 1.0 / lib},
                    {"tight_loop_ns_per_step", ns_tight}, {"tight_loop_simulations_per_second", 1.0 / tight},
                    {"ratio_to_tight_loop", lib / tight}});
  }
  if (o.json) {
    std::cout << nlohmann::json{{"simulation", rows}}.dump(2) << '\n';
    return;
  }
  std::printf("smctune bench: one simulation, one thread (best of repeated runs)\n");
  std::printf("%-8s %8s %12s %12s %14s %14s %8s\n", "Ts", "steps", "ns/step", "sims/s", "tight ns/step", "tight sims/s",
              "ratio");
  for (const auto& r : rows)
    std::printf("%-8g %8ld %12.1f %12.1f %14.1f %14.1f %8.3f\n", r["Ts"].get<double>(), r["steps"].get<long>(),
                r["ns_per_step"].get<double>(), r["simulations_per_second"].get<double>(),
                r["tight_loop_ns_per_step"].get<double>(), r["tight_loop_simulations_per_second"].get<double>(),
                r["ratio_to_tight_loop"].get<double>());
  std::printf("ratio = smctune / tight loop (tests/bench/tight_loop.cpp), same model, measured in this run\n");
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "time the simulator against a hand-written loop");
  cmd->add_flag("--json", options->json, "print one JSON document on stdout");
  cmd->add_option("--min-time", options->min_time, "seconds of timing per configuration")->check(CLI::PositiveNumber);
  cmd->callback([options] { run_bench(*options); });
}

}  // namespace smctune::cli
