// write_file_atomic (report/atomic_file.hpp) under faults that also bind root: a parent
// that is a regular file, a directory the kernel refuses files in (/proc), and a full
// device (RLIMIT_FSIZE in a child, the same failed write(2) as ENOSPC). Each failure is a
// runtime_error naming the path with the system's reason, and leaves neither the target
// nor the temporary file; an existing target keeps its old content whole.
#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "report/atomic_file.hpp"
#include "support/cli_runner.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::size_t entries(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

std::string message_of(const std::filesystem::path& path, const std::string& content) {
  try {
    write_file_atomic(path, content);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("atomic file: writes, replaces whole, creates parents, leaves no temporary", "[atomic_file]") {
  const std::filesystem::path dir = test::temporary_directory("atomic");
  write_file_atomic(dir / "a" / "b" / "x.txt", "first");
  CHECK(slurp(dir / "a" / "b" / "x.txt") == "first");
  write_file_atomic(dir / "a" / "b" / "x.txt", std::string(100000, 'y'));
  CHECK(slurp(dir / "a" / "b" / "x.txt") == std::string(100000, 'y'));
  CHECK(entries(dir / "a" / "b") == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("atomic file: a parent that is a regular file is refused with the path", "[atomic_file][faults]") {
  const std::filesystem::path dir = test::temporary_directory("atomic-notdir");
  test::write_text((dir / "plain").string(), "not a directory");
  const std::string message = message_of(dir / "plain" / "out" / "x.json", "{}");
  CHECK_THAT(message, Contains((dir / "plain" / "out").string()));
  CHECK_THAT(message, Contains("cannot create the output directory"));
  CHECK_THAT(message, Contains("Not a directory"));
  CHECK(slurp(dir / "plain") == "not a directory");
  CHECK(entries(dir) == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("atomic file: a directory that refuses new files (/proc) is refused with the path", "[atomic_file][faults]") {
  REQUIRE(std::filesystem::is_directory("/proc/self"));
  const std::filesystem::path target = "/proc/self/smctune-result.json";
  const std::string message = message_of(target, "{}");
  CHECK_THAT(message, Contains(target.string() + ": cannot write: "));
  CHECK_FALSE(std::filesystem::exists(target));
}

TEST_CASE("atomic file: a full device fails the write, keeps the old file and removes the temporary",
          "[atomic_file][faults]") {
  const std::filesystem::path dir = test::temporary_directory("atomic-full");
  const std::filesystem::path target = dir / "result.csv";
  write_file_atomic(target, "old content\n");
  // In a child whose files may not grow past 4 KiB (root included), write 64 KiB.
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(3);
    const std::string message = message_of(target, std::string(65536, 'z'));
    const bool named = message.find(target.string() + ": cannot write: ") != std::string::npos;
    ::_exit(message.empty() ? 1 : named ? 0 : 2);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);  // 1: the write "succeeded"; 2: the message lacks the path
  CHECK(slurp(target) == "old content\n");
  CHECK(entries(dir) == 1);  // no temporary left behind
  std::filesystem::remove_all(dir);
}
