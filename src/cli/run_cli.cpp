// smctune's command line as a library function: every verb (simulate, evaluate, tune,
// pareto, validate, report, cost, ...) for the plant types registered when it is called.
// Parses arguments with CLI11 and calls the library; all logic lives in the library.
// Under mpirun or srun, rank 0 runs the command and every other rank serves its
// evaluations (evaluate/rank_distribution.hpp; docs/cluster.md).
#include "cli/run_cli.hpp"

#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "evaluate/evaluator.hpp"
#include "evaluate/rank_distribution.hpp"
#include "util/study_error.hpp"

namespace smctune {

int run_cli(int argc, char** argv) {
  // Lives until run_cli returns: on rank 0 its destructor stops the workers, on every path.
  smctune::RankSession ranks(argc, argv);
  if (ranks.is_worker()) return smctune::Evaluator::serve_ranks(ranks);
  smctune::cli::remember_command_line(argc, argv);
  CLI::App app{"smctune: tune decoupled terminal sliding-mode controllers (DTSMC + PDPRL + STDO)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", SMCTUNE_VERSION);
  smctune::cli::add_simulate_command(app);
  smctune::cli::add_bench_command(app);
  smctune::cli::add_evaluate_command(app);
  smctune::cli::add_reach_command(app);
  smctune::cli::add_fit_command(app);
  smctune::cli::add_tune_command(app);
  smctune::cli::add_reproduce_command(app);
  smctune::cli::add_pareto_command(app);
  smctune::cli::add_report_command(app);
  smctune::cli::add_cost_command(app);
  smctune::cli::add_validate_command(app);
  smctune::cli::add_export_command(app);
  smctune::cli::add_sil_command(app);
  try {
    smctune::check_debug_failure_option();  // a debug value naming no rank is refused, not ignored
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const smctune::StudyError& e) {
    std::cerr << "smctune: refused: " << e.what() << '\n';
    return 2;
  } catch (const smctune::cli::Infeasible& e) {
    std::cerr << "smctune: infeasible: " << e.what() << '\n';
    return 3;
  } catch (const smctune::cli::Interrupted& e) {
    std::cerr << "smctune: interrupted: " << e.what() << '\n';
    return 130;
  } catch (const std::exception& e) {
    std::cerr << "smctune: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace smctune
