#pragma once
// Runs the smctune executable as a child process under conditions a shell cannot set
// portably: a file-size limit (RLIMIT_FSIZE, with SIGXFSZ ignored, so a write past the
// limit fails with EFBIG the way a full disk fails with ENOSPC -- and, unlike chmod, it
// binds root too), or in the background to be killed (fault-injection tests).
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

#include "support/cli_runner.hpp"

namespace smctune::test {

struct ChildOptions {
  std::optional<long> file_size_limit;   // bytes any one file of the child may grow to
  std::vector<std::string> environment;  // NAME=VALUE set in the child
  std::string stdin_path = "/dev/null";  // the child's standard input
};

/// Runs `smctune <arguments...>` from the source directory and waits for it.
CliRun run_cli_child(const std::vector<std::string>& arguments, const ChildOptions& options = {});

/// Starts `smctune <arguments...>` from the source directory with stdout and stderr on
/// /dev/null and returns its pid (the caller waits for it).
pid_t spawn_cli(const std::vector<std::string>& arguments);

}  // namespace smctune::test
