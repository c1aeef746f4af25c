// `smctune tune` end to end on a tiny study (2 scenarios, 3 s horizon, small budgets):
// the same seed gives byte-identical results at 1 and 2 threads; an interrupted run
// resumed with --resume ends byte-identical to an uninterrupted one; SIGINT sent to a
// running child leaves a valid log, a partial result and exit code 130; a refused
// study writes nothing.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/tiny_tune_study.hpp"
#include "report/evaluation_log.hpp"
#include "support/study_text.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

using smctune::test::slurp;

namespace {

const std::string kSmallStages = R"([[tune.stage]]
algorithm = "GN_CRS2_LM"
max_evaluations = 30
[[tune.stage]]
algorithm = "LN_BOBYQA"
max_evaluations = 20
)";

// tuned.json without its "provenance" (wall time, commit, threads, replayed count).
std::string without_provenance(const std::string& path) {
  nlohmann::json j = nlohmann::json::parse(slurp(path));
  REQUIRE(j.contains("provenance"));
  j.erase("provenance");
  return j.dump(1);
}

void expect_same_results(const std::string& a, const std::string& b) {
  CHECK(without_provenance(a + "/tuned.json") == without_provenance(b + "/tuned.json"));
  for (const char* f : {"history.csv", "comparison.csv", "evaluations.log"}) {
    INFO(f);
    const std::string x = slurp(a + "/" + f), y = slurp(b + "/" + f);
    CHECK(!x.empty());
    CHECK(x == y);
  }
}

}  // namespace

TEST_CASE("tune: same seed, 1 and 2 threads, byte-identical results", "[tune][cli]") {
  const std::string dir = test::temporary_directory("tune-threads");
  test::write_text(dir + "/s.toml", test::tiny_study(kSmallStages));
  const auto one = test::run_cli("tune '" + dir + "/s.toml' --threads 1 --quiet --out '" + dir + "/one'");
  const auto two = test::run_cli("tune '" + dir + "/s.toml' --threads 2 --quiet --out '" + dir + "/two'");
  INFO(one.err << two.err);
  REQUIRE(one.exit_code == 0);
  REQUIRE(two.exit_code == 0);
  expect_same_results(dir + "/one", dir + "/two");
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/one/tuned.json"));
  CHECK(j["evaluations"].get<long>() == 50);
  CHECK(j["residuals"]["continuity_k_k1_k2_minus_eps1_eps2"].get<double>() == 0.0);
  CHECK(j["cost"].get<double>() <= j["baseline_tuning_set"]["cost"].get<double>());
  CHECK(j["heldout_set"]["scenarios"].get<long>() == 2);
  CHECK(j["tuning_set"]["per_scenario"].size() == 2);  // one axis: the two lists zipped
  CHECK(j["provenance"].contains("git_commit"));
  CHECK(j["provenance"].contains("nlopt"));
  CHECK_THAT(one.out, Contains("relative") || Contains("improvement"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("tune: --resume after a cut log equals the uninterrupted run, byte for byte", "[tune][cli][resume]") {
  const std::string dir = test::temporary_directory("tune-resume");
  test::write_text(dir + "/s.toml", test::tiny_study(kSmallStages));
  const auto full = test::run_cli("tune '" + dir + "/s.toml' --quiet --out '" + dir + "/full'");
  REQUIRE(full.exit_code == 0);
  // The log of a run killed after 23 records, in the middle of writing the 24th.
  std::filesystem::create_directories(dir + "/cut");
  const std::string log = slurp(dir + "/full/evaluations.log");
  std::size_t pos = 0;
  for (int lines = 0; lines < 3 + 23; ++lines) pos = log.find('\n', pos) + 1;
  test::write_text(dir + "/cut/evaluations.log", log.substr(0, pos + 17));
  const auto resumed = test::run_cli("tune '" + dir + "/s.toml' --resume --quiet --out '" + dir + "/cut'");
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  expect_same_results(dir + "/full", dir + "/cut");
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/cut/tuned.json"));
  CHECK(j["provenance"]["replayed_evaluations"].get<long>() == 23);

  // A resume with another seed is refused (the log belongs to a different run).
  const auto other = test::run_cli("tune '" + dir + "/s.toml' --resume --seed 5 --quiet --out '" + dir + "/cut'");
  CHECK(other.exit_code == 2);
  CHECK_THAT(other.err, Contains("different study"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("tune: SIGINT to a running child leaves a valid log, a partial result and exit 130", "[tune][cli][sigint]") {
  const std::string dir = test::temporary_directory("tune-sigint");
  test::write_text(dir + "/s.toml", test::tiny_study("[[tune.stage]]\nalgorithm = \"GN_CRS2_LM\"\nmax_evaluations = 100000\n"));
  const std::string out = dir + "/out";
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    const std::string study = dir + "/s.toml";
    ::execl(SMCTUNE_CLI_PATH, "smctune", "tune", study.c_str(), "--quiet", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the child has logged 40 evaluations (at most 20 s).
  const std::string log_path = out + "/evaluations.log";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::size_t records = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string text = slurp(log_path);
    records = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    if (records >= 3 + 40) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  REQUIRE(records >= 3 + 40);
  REQUIRE(::kill(child, SIGINT) == 0);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  // The log reads back completely: every record whole, indices in order.
  const auto logged = read_evaluation_log(log_path);
  CHECK(logged.size() >= 40);
  CHECK(slurp(log_path).back() == '\n');
  const nlohmann::json j = nlohmann::json::parse(slurp(out + "/tuned.json"));
  CHECK(j["termination"] == "interrupted");
  CHECK(j["interrupted"] == true);
  CHECK(j["evaluations"].get<std::size_t>() == logged.size());
  const std::string history = slurp(out + "/history.csv");
  CHECK(static_cast<std::size_t>(std::count(history.begin(), history.end(), '\n')) == logged.size() + 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("tune: a refused study writes nothing", "[tune][cli]") {
  const std::string dir = test::temporary_directory("tune-refused");
  std::string text = test::tiny_study("[[tune.stage]]\nalgorithm = \"LN_NELDERMEAD\"\n");
  text.replace(text.find("[tune]\n"), 7, "[tune]\nconstraint = \"equality\"\n");
  text.replace(text.find("eps1_share = { lower = 0.1, upper = 0.9 }"), 41,
               "eps1 = { lower = 1.0, upper = 9.0 }\neps2 = { lower = 1.0, upper = 9.0 }");
  test::write_text(dir + "/s.toml", text);
  const auto run = test::run_cli("tune '" + dir + "/s.toml' --quiet --out '" + dir + "/out'");
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Contains("s.toml:"));
  CHECK_THAT(run.err, Contains("'tune.stage[0].algorithm'"));
  CHECK_THAT(run.err, Contains("GN_ISRES, LN_COBYLA, AUGLAG, AUGLAG_EQ"));
  CHECK_THAT(run.err, Contains("got LN_NELDERMEAD"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
  std::filesystem::remove_all(dir);
}
