// smctune: the command-line tool, the built-in plant types only (cli/run_cli.hpp).
#include "cli/run_cli.hpp"

int main(int argc, char** argv) { return smctune::run_cli(argc, argv); }
