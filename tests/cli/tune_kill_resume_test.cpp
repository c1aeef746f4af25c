// A tuning run killed with SIGKILL (no handler runs, no result is written, the log may
// end in a partial record) and continued with `tune --resume` ends with the same bytes
// as a run never interrupted: tuned.json (outside "provenance"), history.csv,
// comparison.csv and evaluations.log.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "support/child_process.hpp"
#include "support/cli_runner.hpp"
#include "support/small_tune_study.hpp"

using namespace smctune;
namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::size_t lines_of(const std::string& path) {
  const std::string text = slurp(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

TEST_CASE("tune: SIGKILL mid-run, then --resume, gives the uninterrupted run's bytes", "[tune][cli][resume][faults]") {
  const std::string dir = test::temporary_directory("tune-kill");
  constexpr int kGlobal = 150, kLocal = 30;
  test::write_text(dir + "/s.toml", test::small_tune_study(kGlobal, kLocal));
  const std::string killed = dir + "/killed", full = dir + "/full";

  // Kill the run once it has logged 30 evaluations (of 180).
  const pid_t child = test::spawn_cli({"tune", dir + "/s.toml", "--quiet", "--out", killed});
  REQUIRE(child > 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lines_of(killed + "/evaluations.log") < 3 + 30 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  REQUIRE(::kill(child, SIGKILL) == 0);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFSIGNALED(status));  // killed, not finished
  const std::size_t logged = lines_of(killed + "/evaluations.log") - 3;
  INFO(logged << " evaluations logged when killed");
  CHECK(logged >= 30);
  CHECK(logged < kGlobal + kLocal);
  CHECK_FALSE(fs::exists(killed + "/tuned.json"));

  const auto resumed = test::run_cli_child({"tune", dir + "/s.toml", "--resume", "--quiet", "--out", killed});
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  const auto uninterrupted = test::run_cli_child({"tune", dir + "/s.toml", "--quiet", "--out", full});
  REQUIRE(uninterrupted.exit_code == 0);

  for (const char* f : {"history.csv", "comparison.csv", "evaluations.log"}) {
    INFO(f);
    const std::string a = slurp(full + "/" + f), b = slurp(killed + "/" + f);
    CHECK(!a.empty());
    CHECK(a == b);
  }
  nlohmann::json a = nlohmann::json::parse(slurp(full + "/tuned.json"));
  nlohmann::json b = nlohmann::json::parse(slurp(killed + "/tuned.json"));
  CHECK(b["provenance"]["replayed_evaluations"].get<std::size_t>() == logged);
  CHECK(a["evaluations"].get<long>() == kGlobal + kLocal);
  a.erase("provenance");
  b.erase("provenance");
  CHECK(a.dump() == b.dump());
  for (const auto& e : fs::directory_iterator(killed))  // no temporary left by the killed run
    CHECK(e.path().string().find(".tmp") == std::string::npos);
  fs::remove_all(dir);
}
