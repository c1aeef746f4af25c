// The user's own smctune: every verb of the smctune command line, with the
// reaction-wheel pendulum as [plant] type = "reaction_wheel".
#include "cli/run_cli.hpp"
#include "reaction_wheel_pendulum.hpp"
#include "sim/register_plant.hpp"

int main(int argc, char** argv) {
  smctune::register_plant<user::ReactionWheelPendulum>("reaction_wheel");
  return smctune::run_cli(argc, argv);
}
