// `mpirun -np N smctune evaluate|tune|pareto` end to end against one process:
// every output file and stdout byte-identical (tuned.json outside "provenance"), with
// uneven and empty blocks; a rank that throws ends the run with exit 1 and its message,
// promptly; SIGINT to rank 0 leaves a partial result and a log that --resume, again
// over two ranks, completes to the uninterrupted run's bits. Every mpirun runs under
// `timeout`, and ctest puts a timeout on each test, so a hang fails instead of waiting.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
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

using namespace smctune;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// As root (CI) OpenMPI wants --allow-run-as-root; --oversubscribe lets N exceed the
// cores. Shared memory between ranks without the CMA single-copy path (containers often
// forbid it).
const std::string kMpirunFlags = "--allow-run-as-root --oversubscribe --mca btl self,vader";
const std::string kMpiEnvironment = "OMPI_MCA_btl_vader_single_copy_mechanism=none";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// smctune <arguments> over `ranks` ranks, from the source directory, killed after 120 s.
test::CliRun run_ranks(int ranks, const std::string& arguments, const std::string& environment = "") {
  const std::string dir = test::temporary_directory("mpi-run");
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  const std::string command = std::string("cd '") + SMCTUNE_SOURCE_DIR + "' && env " + kMpiEnvironment + " " +
                              environment + " timeout -k 5 120 '" + SMCTUNE_MPIRUN + "' " + kMpirunFlags + " -np " +
                              std::to_string(ranks) + " '" + SMCTUNE_CLI_PATH + "' " + arguments + " > '" + out +
                              "' 2> '" + err + "' < /dev/null";
  const int status = std::system(command.c_str());
  test::CliRun run{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  fs::remove_all(dir);
  return run;
}

// `mpirun -np 2 smctune <verb> <study> --quiet --out <out>` started in the background
// (stdout and stderr to /dev/null); returns mpirun's pid.
pid_t start_two_ranks(const char* verb, const std::string& study, const std::string& out) {
  const pid_t child = ::fork();
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    ::setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", 1);
    ::execl(SMCTUNE_MPIRUN, "mpirun", "--allow-run-as-root", "--oversubscribe", "--mca", "btl", "self,vader", "-np", "2",
            SMCTUNE_CLI_PATH, verb, study.c_str(), "--quiet", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return child;
}

// Waits (at most 60 s) until the file at `path` has `lines` lines; returns how many it has.
std::size_t wait_for_lines(const std::string& path, std::size_t lines) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::size_t count = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string text = slurp(path);
    count = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    if (count >= lines) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return count;
}

// The pid of rank 0 among mpirun's children (OMPI_COMM_WORLD_RANK=0 in its
// environment), or -1.
pid_t rank_zero_of(pid_t mpirun) {
  for (const auto& task : fs::directory_iterator("/proc/" + std::to_string(mpirun) + "/task")) {
    std::istringstream children(slurp(task.path().string() + "/children"));
    pid_t pid = 0;
    while (children >> pid) {
      const std::string environment = slurp("/proc/" + std::to_string(pid) + "/environ");
      if (environment.find(std::string("OMPI_COMM_WORLD_RANK=0") + '\0') != std::string::npos) return pid;
    }
  }
  return -1;
}

// A JSON document without its "provenance" (wall time, commit, threads, ranks, study
// hashes): the only part allowed to differ between one process and N ranks.
std::string json_without_provenance(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  REQUIRE(j.contains("provenance"));
  j.erase("provenance");
  return j.dump(1);
}

std::string without_provenance(const std::string& path) { return json_without_provenance(slurp(path)); }

bool has_provenance(const fs::path& file) {
  const std::string name = file.filename().string();
  return name == "tuned.json" || name == "evaluate.json" || name == "simulate.json" || name == "run.json";
}

// The run record, the study copy and the report (report/run_report.hpp) beside a verb's
// own files: compared too, but not counted.
bool is_report_file(const std::string& relative) {
  return relative == "run.json" || relative == "report.md" || relative == "report.html" ||
         relative.rfind("study/", 0) == 0 || relative.rfind("report/", 0) == 0 ||
         relative.find("/study/") != std::string::npos || relative.find("/report/") != std::string::npos;
}

// report.md up to its provenance block, the only part allowed to differ.
std::string report_without_provenance(const std::string& path) {
  const std::string text = slurp(path);
  return text.substr(0, text.find("<!-- provenance"));
}

// Every file of two output trees equal (JSON results outside "provenance", report.md
// outside its provenance block; figures and report.html, which embeds them, are
// gnuplot's bytes and not compared); returns the number of the verb's own files compared.
std::size_t expect_same_tree(const std::string& a, const std::string& b) {
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a)) {
    if (!entry.is_regular_file()) continue;
    const std::string relative = fs::relative(entry.path(), a).string();
    INFO(relative);
    REQUIRE(fs::exists(b + "/" + relative));
    const std::string ext = entry.path().extension().string();
    if (has_provenance(entry.path()))
      CHECK(without_provenance(entry.path().string()) == without_provenance(b + "/" + relative));
    else if (entry.path().filename() == "report.md")
      CHECK(report_without_provenance(entry.path().string()) == report_without_provenance(b + "/" + relative));
    else if (ext != ".png" && ext != ".svg" && ext != ".html")
      CHECK(slurp(entry.path().string()) == slurp(b + "/" + relative));
    if (!is_report_file(relative)) ++files;
  }
  std::size_t in_a = 0, in_b = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a)) in_a += entry.is_regular_file() ? 1 : 0;
  for (const auto& entry : fs::recursive_directory_iterator(b)) in_b += entry.is_regular_file() ? 1 : 0;
  CHECK(in_b == in_a);
  return files;
}

// 4 scenarios in the tuning set (3 ranks: blocks of 2, 1, 1), 2 in the held-out set
// (3 ranks: one block empty), 3 s horizon.
const std::string kStudy = R"([study]
name = "tiny-ranks"
seed = 4
[plant]
type = "cart_pendulum"
[initial]
x1_deg = -30.0
[simulation]
Ts = 1e-3
horizon = 3.0
[controller]
laws = ["pdprl", "fprl"]
[scenarios]
default = "four"
[scenarios.disturbances]
none = []
sine = [{ type = "sine", amplitude = 0.2, omega = 1.0 }]
noisy = [{ type = "noise", rms = 0.1, omega_c = 20.0 }]
[[scenarios.sets.four]]
x1_deg = [-30.0, 20.0]
[[scenarios.sets.four]]
disturbance = ["sine", "noisy"]
[[scenarios.sets.other]]
samples = 2
seed = 9
x1_deg = { uniform = [-40.0, 40.0] }
[objective.terms]
settling_time_x1 = { weight = 1.0, aggregate = "mean", scale = "baseline" }
chattering_tv = { weight = 0.5, aggregate = "max", scale = "baseline" }
[tune]
law = "pdprl"
scenario_set = "four"
heldout_set = "other"
[tune.free]
k2 = { lower = 1.0, upper = 20.0, log = true }
beta2 = { lower = 0.2, upper = 0.9 }
lambda1 = { lower = 1.0, upper = 10.0, log = true }
)";

const std::string kStages = R"([[tune.stage]]
algorithm = "GN_CRS2_LM"
max_evaluations = 20
[[tune.stage]]
algorithm = "LN_BOBYQA"
max_evaluations = 10
)";

}  // namespace

TEST_CASE("mpirun evaluate: 2 and 3 ranks give one process's bytes", "[mpi][evaluate]") {
  const std::string dir = test::temporary_directory("mpi-evaluate");
  test::write_text(dir + "/s.toml", kStudy + kStages);
  for (const std::string set : {"four", "other"}) {
    INFO("set " << set);
    const std::string args = "evaluate '" + dir + "/s.toml' --scenarios " + set + " --json --out '" + dir;
    const auto one = test::run_cli(args + "/one-" + set + "' --threads 2");
    REQUIRE(one.exit_code == 0);
    for (int ranks : {2, 3}) {
      INFO(ranks << " ranks");
      const std::string out = "/ranks" + std::to_string(ranks) + "-" + set;
      const auto many = run_ranks(ranks, args + out + "' --threads " + (ranks == 3 ? "2" : "1"));
      INFO(many.err);
      REQUIRE(many.exit_code == 0);
      CHECK(json_without_provenance(many.out) == json_without_provenance(one.out));
      CHECK(expect_same_tree(dir + "/one-" + set, dir + out) == 3);
    }
  }
  fs::remove_all(dir);
}

// Units of unequal cost in index order (the claims balance them; docs/cluster.md): 40
// scenarios, the first 20 kicked off balance at once (they fall within about half a
// second), the last 20 over the whole horizon; with the scalar backend 40 units, with
// the batch backend 5 or 10.
const std::string kKick = "kick = [{ type = \"step\", value = 1000.0, t_step = 0.1 }]\n";
const std::string kUnequalSet = R"([[scenarios.sets.unequal]]
disturbance = ["kick", "none"]
[[scenarios.sets.unequal]]
x1_deg = { from = -38.0, to = 38.0, step = 4.0 }
)";

TEST_CASE("mpirun evaluate: units of unequal cost over 2 and 3 ranks, both backends, give one process's bytes",
          "[mpi][evaluate][balance]") {
  const std::string dir = test::temporary_directory("mpi-unequal");
  std::string study = kStudy;
  study.insert(study.find("[[scenarios.sets.four]]"), kUnequalSet);
  study.insert(study.find("none = []"), kKick);
  test::write_text(dir + "/s.toml", study + kStages);
  for (const std::string backend : {"batch", "scalar"}) {
    INFO("backend " << backend);
    const std::string args =
        "evaluate '" + dir + "/s.toml' --scenarios unequal --backend " + backend + " --no-report --json --out '" + dir;
    const auto one = test::run_cli(args + "/one-" + backend + "' --threads 1");
    INFO(one.err);
    REQUIRE(one.exit_code == 0);
    for (const auto& evaluation : nlohmann::json::parse(one.out)["evaluations"]) {
      CHECK(evaluation["scenarios"].get<int>() == 40);
      CHECK(evaluation["failures"].get<int>() == 20);  // the kicked half falls, the other runs to the end
    }
    for (const auto& [ranks, threads] : {std::pair{2, 1}, std::pair{3, 2}}) {
      INFO(ranks << " ranks x " << threads << " threads");
      const std::string out = "/ranks" + std::to_string(ranks) + "-" + backend;
      const auto many = run_ranks(ranks, args + out + "' --threads " + std::to_string(threads));
      INFO(many.err);
      REQUIRE(many.exit_code == 0);
      CHECK(json_without_provenance(many.out) == json_without_provenance(one.out));
      CHECK(expect_same_tree(dir + "/one-" + backend, dir + out) == 3);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("mpirun tune: 2 ranks give one process's bytes", "[mpi][tune]") {
  const std::string dir = test::temporary_directory("mpi-tune");
  test::write_text(dir + "/s.toml", kStudy + kStages);
  const auto one = test::run_cli("tune '" + dir + "/s.toml' --quiet --json --threads 2 --out '" + dir + "/one'");
  INFO(one.err);
  REQUIRE(one.exit_code == 0);
  const auto two = run_ranks(2, "tune '" + dir + "/s.toml' --quiet --json --threads 1 --out '" + dir + "/two'");
  INFO(two.err);
  REQUIRE(two.exit_code == 0);
  CHECK(expect_same_tree(dir + "/one", dir + "/two") == 4);  // tuned.json, history.csv, comparison.csv, log
  nlohmann::json a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  a.erase("provenance");
  b.erase("provenance");
  CHECK(a == b);
  CHECK(a["evaluations"].get<long>() == 30);
  fs::remove_all(dir);
}

TEST_CASE("mpirun pareto: 2 ranks give one process's bytes", "[mpi][pareto]") {
  const std::string dir = test::temporary_directory("mpi-pareto");
  test::write_text(dir + "/s.toml", kStudy + R"([tune.free.r1]
lower = 0.1
upper = 0.9
[[tune.stage]]
algorithm = "LN_BOBYQA"
max_evaluations = 12
[pareto]
laws = ["fprl", "pdprl"]
budget = 24
population = 8
epsilon_points = 2
weights = [0.0, 1.0]
reference = [3.0, 100000.0]
)");
  const auto one = test::run_cli("pareto '" + dir + "/s.toml' --quiet --out '" + dir + "/one'");
  INFO(one.err);
  REQUIRE(one.exit_code == 0);
  const auto two = run_ranks(2, "pareto '" + dir + "/s.toml' --quiet --out '" + dir + "/two'");
  INFO(two.err);
  REQUIRE(two.exit_code == 0);
  // stdout names the output directory, which differs; the front's rows do not.
  const auto rows = [](const std::string& text) { return text.substr(0, text.find("wrote ")); };
  CHECK(rows(one.out) == rows(two.out));
  CHECK(expect_same_tree(dir + "/one", dir + "/two") >= 5 + 8);  // pareto.json, the CSVs, one log per run
  fs::remove_all(dir);
}

TEST_CASE("mpirun: a rank that throws ends the run with exit 1 and its message", "[mpi][failure]") {
  const std::string dir = test::temporary_directory("mpi-failure");
  test::write_text(dir + "/s.toml", kStudy + kStages);
  for (int failing : {1, 2, 0}) {
    INFO("failing rank " << failing);
    const auto start = std::chrono::steady_clock::now();
    const auto run = run_ranks(3, "tune '" + dir + "/s.toml' --quiet --out '" + dir + "/out'",
                               "SMCTUNE_DEBUG_FAIL_RANK=" + std::to_string(failing));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    INFO(run.err);
    CHECK(run.exit_code == 1);  // not timeout's 124: no hang
    CHECK(seconds < 60.0);
    CHECK_THAT(run.err, Contains("smctune: error: "));
    CHECK_THAT(run.err, Contains("injected failure on rank " + std::to_string(failing)));
    if (failing != 0) CHECK_THAT(run.err, Contains("rank " + std::to_string(failing) + " of 3: "));
    CHECK_FALSE(fs::exists(dir + "/out/tuned.json"));
  }
  fs::remove_all(dir);
}

TEST_CASE("mpirun: a rank that throws in the middle of its claims ends the run with exit 1, promptly", "[mpi][failure]") {
  // The tuning set "unequal" has units to claim (40 scenarios: 5 batches at 8 lanes, 10 at
  // 4, 40 with the scalar backend), so the failing rank holds units and, a worker, has a
  // claim in flight when it throws; the others go on claiming until rank 0 hears of it.
  const std::string dir = test::temporary_directory("mpi-claim-failure");
  std::string study = kStudy;
  study.insert(study.find("[[scenarios.sets.four]]"), kUnequalSet);
  study.insert(study.find("none = []"), kKick);
  study.replace(study.find("scenario_set = \"four\""), std::string("scenario_set = \"four\"").size(),
                "scenario_set = \"unequal\"");
  test::write_text(dir + "/s.toml", study + kStages);
  for (const std::string backend : {"batch", "scalar"})
    for (int failing : {1, 2, 0}) {
      INFO("failing rank " << failing << ", backend " << backend);
      const auto start = std::chrono::steady_clock::now();
      const auto run = run_ranks(3, "tune '" + dir + "/s.toml' --quiet --threads 2 --backend " + backend + " --out '" + dir + "/out'",
                                 "SMCTUNE_DEBUG_FAIL_CLAIM=" + std::to_string(failing));
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      INFO(run.err);
      CHECK(run.exit_code == 1);  // not timeout's 124: no rank waits for a claim or a grant
      CHECK(seconds < 60.0);
      CHECK_THAT(run.err, Contains("injected failure in a claim on rank " + std::to_string(failing)));
      if (failing != 0) CHECK_THAT(run.err, Contains("rank " + std::to_string(failing) + " of 3: "));
      CHECK_FALSE(fs::exists(dir + "/out/tuned.json"));
    }
  fs::remove_all(dir);
}

TEST_CASE("mpirun: a failing-rank debug value that names no rank of the run is refused with exit 2", "[mpi][failure]") {
  const std::string dir = test::temporary_directory("mpi-failure-range");
  test::write_text(dir + "/s.toml", kStudy + kStages);
  for (const std::string variable : {"SMCTUNE_DEBUG_FAIL_RANK", "SMCTUNE_DEBUG_FAIL_CLAIM"})
    for (const char* value : {"3", "-1", "one"}) {
      INFO(variable << "=" << value);
      const auto run = run_ranks(3, "tune '" + dir + "/s.toml' --quiet --out '" + dir + "/out'", variable + "=" + value);
      INFO(run.err);
      CHECK(run.exit_code == 2);
      CHECK_THAT(run.err, Contains(variable + "=" + value + ": rule an integer rank 0 <= R < N (N = 3, the ranks of this run)"));
      CHECK_FALSE(fs::exists(dir + "/out"));
    }
  fs::remove_all(dir);
}

TEST_CASE("mpirun tune: SIGINT to rank 0 leaves a partial result that --resume completes", "[mpi][tune][sigint]") {
  const std::string dir = test::temporary_directory("mpi-sigint");
  const std::string stages = "[[tune.stage]]\nalgorithm = \"GN_CRS2_LM\"\nmax_evaluations = 200\n";
  test::write_text(dir + "/s.toml", kStudy + stages);
  const std::string out = dir + "/out";
  const pid_t child = start_two_ranks("tune", dir + "/s.toml", out);
  REQUIRE(child > 0);
  const std::string log_path = out + "/evaluations.log";
  const std::size_t records = wait_for_lines(log_path, 3 + 30);
  const pid_t rank0 = rank_zero_of(child);
  if (records < 3 + 30 || rank0 <= 0) ::kill(child, SIGKILL);
  REQUIRE(records >= 3 + 30);
  REQUIRE(rank0 > 0);
  REQUIRE(::kill(rank0, SIGINT) == 0);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);  // mpirun reports rank 0's code
  const nlohmann::json partial = nlohmann::json::parse(slurp(out + "/tuned.json"));
  CHECK(partial["termination"] == "interrupted");
  CHECK(partial["evaluations"].get<long>() < 200);

  const auto resumed = run_ranks(2, "tune '" + dir + "/s.toml' --resume --quiet --out '" + out + "'");
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  const auto full = test::run_cli("tune '" + dir + "/s.toml' --quiet --out '" + dir + "/full'");
  REQUIRE(full.exit_code == 0);
  CHECK(expect_same_tree(dir + "/full", out) == 4);
  fs::remove_all(dir);
}

TEST_CASE("mpirun tune: SIGUSR1 to mpirun is forwarded, rank 0 stops as on SIGINT, mpirun exits 130",
          "[mpi][tune][sigint]") {
  const std::string dir = test::temporary_directory("mpi-sigusr1");
  const std::string stages = "[[tune.stage]]\nalgorithm = \"GN_CRS2_LM\"\nmax_evaluations = 200\n";
  test::write_text(dir + "/s.toml", kStudy + stages);
  const std::string out = dir + "/out";
  const pid_t child = start_two_ranks("tune", dir + "/s.toml", out);
  REQUIRE(child > 0);
  const std::string log_path = out + "/evaluations.log";
  const std::size_t records = wait_for_lines(log_path, 3 + 30);
  if (records < 3 + 30) ::kill(child, SIGKILL);
  REQUIRE(records >= 3 + 30);
  // To mpirun itself: Open MPI's mpirun cannot forward SIGINT (it aborts the job and
  // exits 1 whatever the ranks return), but it forwards SIGUSR1 to every rank.
  REQUIRE(::kill(child, SIGUSR1) == 0);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);  // rank 0's code, as mpirun reports it
  const nlohmann::json partial = nlohmann::json::parse(slurp(out + "/tuned.json"));
  CHECK(partial["termination"] == "interrupted");
  CHECK(partial["evaluations"].get<long>() < 200);

  const auto resumed = run_ranks(2, "tune '" + dir + "/s.toml' --resume --quiet --out '" + out + "'");
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  const auto full = test::run_cli("tune '" + dir + "/s.toml' --quiet --out '" + dir + "/full'");
  REQUIRE(full.exit_code == 0);
  CHECK(expect_same_tree(dir + "/full", out) == 4);
  fs::remove_all(dir);
}

// A generation pool (Evaluator::evaluate_many) over ranks: whole candidates per rank on a
// set of 4 scenarios (fewer than 8 per rank), scenario blocks of every candidate on one
// of 24 (3 ranks: 8 each) and for a generation of fewer candidates than ranks.
// "wide": 24 scenarios, full batches only; "single": one scenario, whose generations of
// 7 run their candidates side by side in a batch's lanes (2 units over 2 cores, 3 over 3
// ranks; docs/batch-backend.md "Lanes across candidates").
const std::string kGenerationSets = R"([[scenarios.sets.wide]]
x1_deg = [-40.0, -30.0, -20.0, -10.0, 10.0, 20.0, 30.0, 40.0]
[[scenarios.sets.wide]]
disturbance = ["none", "sine", "noisy"]
[[scenarios.sets.single]]
x1_deg = [20.0]
[[scenarios.sets.single]]
disturbance = ["noisy"]
)";

TEST_CASE("mpirun tune (cmaes) and pareto (nsga2): whole generations over 2 and 3 ranks give one process's bytes",
          "[mpi][tune][pareto][generation]") {
  const std::string dir = test::temporary_directory("mpi-generation");
  for (const std::string set : {"four", "wide", "single"}) {
    INFO("tuning set " << set);
    // 23 = 7 + 7 + 7 + 2: the last generation, cut by the cap, has fewer candidates than 3 ranks.
    std::string study = kStudy + kGenerationSets + "[[tune.stage]]\nalgorithm = \"cmaes\"\nmax_evaluations = 23\n";
    const std::size_t at = study.find("scenario_set = \"four\"");
    study.replace(at, std::string("scenario_set = \"four\"").size(), "scenario_set = \"" + set + "\"");
    test::write_text(dir + "/" + set + ".toml", study);
    const std::string args = "tune '" + dir + "/" + set + ".toml' --quiet --json --out '" + dir;
    const auto one = test::run_cli(args + "/one-" + set + "' --threads 2");
    INFO(one.err);
    REQUIRE(one.exit_code == 0);
    for (int ranks : {2, 3}) {
      INFO(ranks << " ranks");
      const std::string out = "/ranks" + std::to_string(ranks) + "-" + set;
      const auto many = run_ranks(ranks, args + out + "' --threads 1");
      INFO(many.err);
      REQUIRE(many.exit_code == 0);
      CHECK(json_without_provenance(many.out) == json_without_provenance(one.out));
      CHECK(expect_same_tree(dir + "/one-" + set, dir + out) == 4);
    }
  }
  test::write_text(dir + "/p.toml", kStudy + kStages + R"([pareto]
laws = ["pdprl"]
methods = ["nsga2"]
budget = 40
population = 8
reference = [3.0, 100000.0]
)");
  const auto one = test::run_cli("pareto '" + dir + "/p.toml' --quiet --out '" + dir + "/p-one'");
  INFO(one.err);
  REQUIRE(one.exit_code == 0);
  const auto three = run_ranks(3, "pareto '" + dir + "/p.toml' --quiet --out '" + dir + "/p-three'");
  INFO(three.err);
  REQUIRE(three.exit_code == 0);
  CHECK(expect_same_tree(dir + "/p-one", dir + "/p-three") >= 3);
  fs::remove_all(dir);
}

TEST_CASE("mpirun pareto: SIGUSR1 to mpirun stops it as SIGINT does, exit 130, and --resume completes it",
          "[mpi][pareto][sigint]") {
  const std::string dir = test::temporary_directory("mpi-pareto-sigusr1");
  test::write_text(dir + "/s.toml", kStudy + kStages + R"([pareto]
laws = ["pdprl"]
methods = ["nsga2"]
budget = 400
population = 8
reference = [3.0, 100000.0]
)");
  const std::string out = dir + "/out";
  const pid_t child = start_two_ranks("pareto", dir + "/s.toml", out);
  REQUIRE(child > 0);
  const std::string log_path = out + "/pdprl_nsga2.log";
  const std::size_t records = wait_for_lines(log_path, 3 + 30);
  if (records < 3 + 30) ::kill(child, SIGKILL);
  REQUIRE(records >= 3 + 30);
  REQUIRE(::kill(child, SIGUSR1) == 0);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);  // rank 0's code, as mpirun reports it
  const nlohmann::json partial = nlohmann::json::parse(slurp(out + "/pareto.json"));
  CHECK(partial["interrupted"] == true);

  const auto resumed = run_ranks(2, "pareto '" + dir + "/s.toml' --resume --quiet --out '" + out + "'");
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  const auto full = test::run_cli("pareto '" + dir + "/s.toml' --quiet --out '" + dir + "/full'");
  REQUIRE(full.exit_code == 0);
  CHECK(expect_same_tree(dir + "/full", out) >= 3);
  fs::remove_all(dir);
}
