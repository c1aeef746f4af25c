// smctune reproduce [--studies DIR] [--out DIR] [--json]
// Regenerates the paper's Fig. 4, Section 3.2.1 and Section 3.2.2 cases from the shipped
// studies into <out>/report.md with figures (default out: results/reproduce).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "report/paper_reproduction.hpp"

namespace smctune::cli {
namespace {

struct ReproduceOptions {
  std::string studies = "studies";
  std::string out = "results/reproduce";
  bool json = false;
};

void run_reproduce(const ReproduceOptions& o) {
  const std::filesystem::path dir = o.studies;
  const nlohmann::json result = write_paper_reproduction(
      {dir / "paper-reaching.toml", dir / "paper-pendulum.toml", dir / "paper-pendulum-disturbed.toml"}, o.out);
  if (o.json) std::cout << result.dump(2) << '\n';
  else std::cout << "wrote " << o.out << "/report.md (figures beside it)\n";
}

}  // namespace

void add_reproduce_command(CLI::App& app) {
  auto options = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand("reproduce", "regenerate the paper's simulations next to its printed values");
  cmd->add_option("--studies", options->studies, "directory of the paper studies (default studies)");
  cmd->add_option("--out", options->out, "output directory (default results/reproduce)");
  cmd->add_flag("--json", options->json, "print the numbers as one JSON document");
  cmd->callback([options] { run_reproduce(*options); });
}

}  // namespace smctune::cli
