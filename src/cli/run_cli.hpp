#pragma once
// The smctune command line (every verb) as a function, for a program that registers its
// own plant types first (sim/register_plant.hpp, docs/user-plants.md):
//
//   int main(int argc, char** argv) {
//     smctune::register_plant<Furuta>("furuta");
//     return smctune::run_cli(argc, argv);
//   }
//
// Returns the process exit status: 0 success, 1 error, 2 refused input (a study or an
// argument), 3 infeasible, 130 interrupted. Under mpirun every rank calls it; ranks other
// than 0 serve evaluations until rank 0 finishes.

namespace smctune {

int run_cli(int argc, char** argv);

}  // namespace smctune
