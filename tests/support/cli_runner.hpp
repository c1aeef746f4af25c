#pragma once
// Runs the smctune executable built beside the tests and captures its stdout, stderr
// and exit code (end-to-end tests of the documented commands).
#include <string>

namespace smctune::test {

struct CliRun {
  int exit_code;
  std::string out;
  std::string err;
};

/// Runs `smctune <arguments>` from the source directory (so studies/... paths work).
CliRun run_cli(const std::string& arguments);

/// The same with stdin read from `input_path` (run_cli: /dev/null).
CliRun run_cli_with_input(const std::string& arguments, const std::string& input_path);

/// A fresh empty temporary directory (removed by the caller or left in /tmp).
std::string temporary_directory(const std::string& tag);

/// Writes text to a file (test fixtures).
void write_text(const std::string& path, const std::string& text);

}  // namespace smctune::test
