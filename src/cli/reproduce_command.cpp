// smctune reproduce [--studies DIR] [--out DIR] [--json] [--quick] [--no-identify] [--comparison DIR]
// Regenerates the paper's Fig. 4, Section 3.2.1 and Section 3.2.2 cases from the shipped
// studies into <out>/report.md with figures (default out: results/reproduce).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "report/atomic_file.hpp"
#include "analysis/paper_reproduction.hpp"
#include "report/paper_reproduction_report.hpp"

namespace smctune::cli {
namespace {

struct ReproduceOptions {
  std::string studies = "studies";
  std::string out = "results/reproduce";
  bool json = false;
  bool quick = false;
  bool no_identify = false;
  std::string comparison = "results";
};

void run_reproduce(const ReproduceOptions& o) {
  const std::filesystem::path dir = o.studies;
  ReproductionInputs inputs{dir / "paper-reaching.toml", dir / "paper-pendulum.toml", dir / "paper-pendulum-disturbed.toml"};
  inputs.identify = !o.no_identify;
  inputs.comparison_results = o.comparison;
  if (o.quick) {  // a small identification budget (tests)
    inputs.identification.global_evaluations = 40;
    inputs.identification.starts = 6;
    inputs.identification.local_searches = 1;
    inputs.identification.local_evaluations = 20;
    inputs.identification.profile_points = 3;
    inputs.identification.profile_evaluations = 5;
  }
  // One result set: staged beside --out (an --out that cannot be one is refused before
  // anything runs), put in place whole (report/atomic_file.hpp); a refused study leaves
  // nothing (the staging folder goes with the exception).
  ResultFolder folder(o.out);
  const PaperReproduction reproduction = reproduce_paper(inputs);
  const nlohmann::json result = write_paper_reproduction(reproduction, folder.staging());
  folder.commit({"reproduce.json"});
  if (o.json) std::cout << result.dump(2) << '\n';
  else std::cout << "wrote " << o.out << "/report.md (figures beside it)\n";
}

}  // namespace

void add_reproduce_command(CLI::App& app) {
  auto options = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand("reproduce", "regenerate the paper's simulations next to its printed values");
  cmd->add_option("--studies", options->studies, "directory of the paper studies (default studies)");
  cmd->add_option("--out", options->out, "output directory (default results/reproduce)")->check(non_empty_out_dir());
  cmd->add_flag("--json", options->json, "print the numbers as one JSON document");
  cmd->add_flag("--quick", options->quick, "identify gamma1, gamma2, p, phi_s with a small budget (a check, not the answer)");
  cmd->add_option("--comparison", options->comparison,
                  "where compare-laws-<law>/tuned.json are read (the three laws tuned; default results)");
  cmd->add_flag("--no-identify", options->no_identify, "skip the identification of gamma1, gamma2, p, phi_s");
  cmd->callback([options] { run_reproduce(*options); });
}

}  // namespace smctune::cli
