#include "support/child_process.hpp"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace smctune::test {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

[[noreturn]] void exec_cli(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  static char name[] = "smctune";
  argv.push_back(name);
  for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  if (::chdir(SMCTUNE_SOURCE_DIR) != 0) ::_exit(126);
  ::execv(SMCTUNE_CLI_PATH, argv.data());
  ::_exit(127);
}

void redirect(int fd, const std::string& path) {
  const int file = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (file < 0 || ::dup2(file, fd) < 0) ::_exit(125);
  ::close(file);
}

}  // namespace

CliRun run_cli_child(const std::vector<std::string>& arguments, const ChildOptions& options) {
  const std::string dir = temporary_directory("child");
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  const pid_t child = ::fork();
  if (child < 0) return {-1, "", "fork failed"};
  if (child == 0) {
    const int in = ::open(options.stdin_path.c_str(), O_RDONLY);
    if (in < 0 || ::dup2(in, STDIN_FILENO) < 0) ::_exit(125);
    redirect(STDOUT_FILENO, out);
    redirect(STDERR_FILENO, err);
    for (const auto& assignment : options.environment) ::putenv(const_cast<char*>(assignment.c_str()));
    if (options.file_size_limit) {
      std::signal(SIGXFSZ, SIG_IGN);  // stays ignored across exec: writes fail with EFBIG instead
      const rlimit limit{static_cast<rlim_t>(*options.file_size_limit), static_cast<rlim_t>(*options.file_size_limit)};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(124);
    }
    exec_cli(arguments);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  CliRun run{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::filesystem::remove_all(dir);
  return run;
}

pid_t spawn_cli(const std::vector<std::string>& arguments) {
  const pid_t child = ::fork();
  if (child == 0) {
    redirect(STDIN_FILENO, "/dev/null");
    redirect(STDOUT_FILENO, "/dev/null");
    redirect(STDERR_FILENO, "/dev/null");
    exec_cli(arguments);
  }
  return child;
}

}  // namespace smctune::test
