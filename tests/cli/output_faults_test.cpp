// Faults on the output path, end to end, with means that bind root too (CI runs as
// root, where a read-only directory still takes writes): an output directory under a
// regular file, an output directory inside /proc, a full device (a file-size limit on
// the child; /dev/full behind the evaluation log), and a corrupt evaluations.log.
// Unwritable or full: exit 1, the message names the path, no partial file is left.
// Corrupt log: exit 2 with file:line, nothing written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/child_process.hpp"
#include "support/cli_runner.hpp"
#include "support/small_tune_study.hpp"

using namespace smctune;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path().string());
  return out;
}

}  // namespace

TEST_CASE("faults: an output directory under a regular file is refused, exit 1, with the path", "[faults][cli]") {
  const std::string dir = test::temporary_directory("fault-notdir");
  test::write_text(dir + "/plain", "x");
  const std::string out = dir + "/plain/results";
  const auto run = test::run_cli_child({"simulate", "studies/paper-pendulum.toml", "--set", "horizon=0.5", "--out", out});
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains(out + ": cannot create the output directory: Not a directory"));
  CHECK(files_in(dir) == std::vector<std::string>{dir + "/plain"});
  fs::remove_all(dir);
}

TEST_CASE("faults: an output directory inside /proc is refused, exit 1, with the path", "[faults][cli]") {
  const std::string out = "/proc/self/smctune-results";
  const auto run = test::run_cli_child({"simulate", "studies/paper-pendulum.toml", "--set", "horizon=0.5", "--out", out});
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains(out + ": cannot create the output directory"));
}

TEST_CASE("faults: a full device fails simulate with exit 1, the path, and no partial file", "[faults][cli]") {
  const std::string dir = test::temporary_directory("fault-full");
  test::ChildOptions full;
  full.file_size_limit = 1024;  // simulate.json of three laws is several KiB
  const auto run =
      test::run_cli_child({"simulate", "studies/paper-pendulum.toml", "--set", "horizon=0.5", "--out", dir}, full);
  CHECK(run.exit_code == 1);
  // Written in the staging folder beside the output folder (docs/outputs.md "Result sets").
  CHECK_THAT(run.err, Contains(dir + ".tmp-"));
  CHECK_THAT(run.err, Contains("/simulate.json: cannot write: File too large"));
  CHECK(files_in(dir).empty());  // neither simulate.json nor its temporary
  for (const auto& e : fs::directory_iterator(fs::path(dir).parent_path()))
    CHECK(e.path().filename().string().rfind(fs::path(dir).filename().string() + ".tmp-", 0) != 0);  // staging removed
  fs::remove_all(dir);
}

TEST_CASE("faults: an evaluation log on a full device (/dev/full) fails tune with exit 1, nothing else written",
          "[faults][cli][tune]") {
  const std::string dir = test::temporary_directory("fault-devfull");
  test::write_text(dir + "/s.toml", test::small_tune_study(10, 0));
  fs::create_directories(dir + "/out");
  fs::create_symlink("/dev/full", dir + "/out/evaluations.log");
  const auto run = test::run_cli_child({"tune", dir + "/s.toml", "--quiet", "--out", dir + "/out"});
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains(dir + "/out/evaluations.log: write failed: No space left on device"));
  CHECK(files_in(dir + "/out") == std::vector<std::string>{dir + "/out/evaluations.log"});
  fs::remove_all(dir);
}

TEST_CASE("faults: a corrupt evaluations.log is refused by --resume with file:line, exit 2, nothing written",
          "[faults][cli][tune]") {
  const std::string dir = test::temporary_directory("fault-corrupt-log");
  test::write_text(dir + "/s.toml", test::small_tune_study(10, 0));
  fs::create_directories(dir + "/out");
  const std::string log = dir + "/out/evaluations.log";
  // A real header (so the fingerprint matches), then a damaged second record.
  const auto fresh = test::run_cli_child({"tune", dir + "/s.toml", "--quiet", "--out", dir + "/fresh"});
  REQUIRE(fresh.exit_code == 0);
  std::string text;
  {
    std::ifstream in(dir + "/fresh/evaluations.log");
    std::string line;
    for (int n = 0; n < 4 && std::getline(in, line); ++n) text += line + "\n";  // header + record 0
  }
  test::write_text(log, text + "1 0 0x1p-1 garbage 0x1p-1 0x1p-1 0x1p+0 0x1p+0 0x1p+0\n");
  const auto run = test::run_cli_child({"tune", dir + "/s.toml", "--resume", "--quiet", "--out", dir + "/out"});
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Contains(log + ":5: evaluation log: "));
  CHECK(files_in(dir + "/out") == std::vector<std::string>{log});
  fs::remove_all(dir);
}
