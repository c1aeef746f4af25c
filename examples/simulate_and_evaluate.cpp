// smctune as a C++ library (docs/study-inheritance.md "Using the installed library"):
// loads a study file, applies `name=value` overrides as `--set` does, simulates the
// study's closed loop once per law, then evaluates every law over the study's default
// scenario set, and prints one line per law.
//
//   simulate_and_evaluate STUDY [name=value ...]
//
// Exit codes as the command line: 0 done, 2 refused input (the message names file:line,
// or the override, the key, the rule and the value), 1 anything else.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "evaluate/evaluator.hpp"
#include "sim/simulation.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s STUDY [name=value ...]\n", argv[0]);
    return 2;
  }
  try {
    smctune::Study study = smctune::load_study(argv[1]);
    smctune::apply_overrides(study, std::vector<std::string>(argv + 2, argv + argc));

    for (const smctune::LawKind law : study.laws) {
      const smctune::SimulationResult run = smctune::simulate(study.closed_loop(law));
      std::printf("simulate %-6s status %-16s settling_time_x1 %.4g s  chattering_tv %.6g\n",
                  std::string(smctune::to_string(law)).c_str(), std::string(smctune::to_string(run.status)).c_str(),
                  run.metrics.settling_time_x1, run.metrics.chattering_tv);
    }

    const smctune::Evaluator evaluator(smctune::evaluation_inputs(study));
    for (const smctune::LawKind law : study.laws) {
      const smctune::Evaluation e = evaluator.evaluate_baseline(law);
      std::printf("evaluate %-6s over %zu scenarios of set '%s': cost %.6g, %zu failures\n",
                  std::string(smctune::to_string(law)).c_str(), evaluator.scenario_set().scenarios.size(),
                  evaluator.scenario_set().name.c_str(), e.cost, e.failures);
    }
  } catch (const smctune::StudyError& e) {
    std::fprintf(stderr, "refused: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
