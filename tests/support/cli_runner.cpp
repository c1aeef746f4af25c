#include "support/cli_runner.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

namespace smctune::test {

static std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string temporary_directory(const std::string& tag) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("smctune-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

CliRun run_cli(const std::string& arguments) { return run_cli_with_input(arguments, "/dev/null"); }

CliRun run_cli_with_input(const std::string& arguments, const std::string& input_path) {
  const std::string dir = temporary_directory("cli");
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  const std::string command = std::string("cd '") + SMCTUNE_SOURCE_DIR + "' && '" + SMCTUNE_CLI_PATH + "' " + arguments +
                              " > '" + out + "' 2> '" + err + "' < '" + input_path + "'";
  const int status = std::system(command.c_str());
  CliRun run{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::filesystem::remove_all(dir);
  return run;
}

}  // namespace smctune::test
