// Result sets are atomic as a whole (report/atomic_file.hpp ResultFolder, docs/outputs.md
// "Result sets"): a verb that fails part-way through writing (a full device: a file-size
// limit on the child; a failed move: SMCTUNE_DEBUG_FAIL_COMMIT) leaves the folder it
// found, or none; and `smctune report` refuses a folder whose files break their rules.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "report/atomic_file.hpp"
#include "support/child_process.hpp"
#include "support/cli_runner.hpp"
#include "support/small_tune_study.hpp"

using namespace smctune;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// Every file under `dir` (relative path -> bytes).
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return out;
}

// Names in `parent` that start with `stem` (the folder and any staging or backup beside it).
std::vector<std::string> beside(const fs::path& parent, const std::string& stem) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(parent))
    if (e.path().filename().string().rfind(stem, 0) == 0) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

const std::vector<std::string> kEvaluate = {"evaluate", "studies/robust-pendulum.toml", "--set", "horizon=1", "--no-report",
                                            "--out"};

std::vector<std::string> with(std::vector<std::string> args, const std::string& last) {
  args.push_back(last);
  return args;
}

}  // namespace

TEST_CASE("result folder: staged entries replace theirs, other entries stay, a failed move is undone",
          "[faults][atomic]") {
  const fs::path dir = test::temporary_directory("result-folder");
  const fs::path target = dir / "run";
  fs::create_directories(target / "report");
  test::write_text((target / "keep.log").string(), "checkpoint");
  test::write_text((target / "a.json").string(), "old a");
  test::write_text((target / "report" / "old.png").string(), "old figure");
  const auto before = tree(target);
  {
    ResultFolder folder(target);
    CHECK(folder.staging() == fs::path(target.string() + ".tmp-" + std::to_string(::getpid())));
    test::write_text((folder.staging() / "a.json").string(), "new a");
    fs::create_directories(folder.staging() / "report");
    test::write_text((folder.staging() / "report" / "new.png").string(), "new figure");
    test::write_text((folder.staging() / "b.csv").string(), "new b");
    // Moves in order b.csv (in: 1), report (old out: 2, new in: 3), a.json last: the
    // third fails, after b.csv went in and the old report/ went out; both go back.
    ::setenv("SMCTUNE_DEBUG_FAIL_COMMIT", "3", 1);
    CHECK_THROWS_WITH(folder.commit({"a.json"}), Contains(target.string() + ": cannot commit the result set") &&
                                                    Contains("is left as it was"));
    ::unsetenv("SMCTUNE_DEBUG_FAIL_COMMIT");
  }
  CHECK(tree(target) == before);
  CHECK(beside(dir, "run") == std::vector<std::string>{"run"});  // no staging, no backup left
  {
    ResultFolder folder(target);
    test::write_text((folder.staging() / "a.json").string(), "new a");
    fs::create_directories(folder.staging() / "report");
    test::write_text((folder.staging() / "report" / "new.png").string(), "new figure");
    folder.commit({"a.json"});
  }
  CHECK(tree(target) == std::map<std::string, std::string>{
                            {"a.json", "new a"}, {"keep.log", "checkpoint"}, {"report/new.png", "new figure"}});
  CHECK(beside(dir, "run") == std::vector<std::string>{"run"});
  {
    ResultFolder folder(dir / "fresh");
    test::write_text((folder.staging() / "x").string(), "x");
  }  // not committed: nothing
  CHECK(beside(dir, "fresh").empty());
  {
    ResultFolder folder(dir / "fresh/");
    test::write_text((folder.staging() / "x").string(), "x");
    folder.commit();
  }
  CHECK(tree(dir / "fresh") == std::map<std::string, std::string>{{"x", "x"}});
  {
    // A bare name (`--out run2`) is a folder in the working directory.
    const fs::path cwd = fs::current_path();
    fs::current_path(dir);
    {
      ResultFolder folder("run2");
      test::write_text((folder.staging() / "x").string(), "x");
      folder.commit();
    }
    fs::current_path(cwd);
  }
  CHECK(tree(dir / "run2") == std::map<std::string, std::string>{{"x", "x"}});
  CHECK(beside(dir, "run2") == std::vector<std::string>{"run2"});
  test::write_text((dir / "file").string(), "");
  CHECK_THROWS_WITH(ResultFolder(dir / "file"), Contains("cannot create the output directory: Not a directory"));
  fs::remove_all(dir);
}

TEST_CASE("result sets on a full device: a fresh folder is absent, an existing one keeps its files",
          "[faults][atomic][cli]") {
  const std::string dir = test::temporary_directory("result-full");
  test::ChildOptions full;
  full.file_size_limit = 16 * 1024;  // scenarios.csv fits, metrics.csv does not
  const std::string fresh = dir + "/fresh";
  auto run = test::run_cli_child(with(kEvaluate, fresh), full);
  INFO(run.err);
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains("/metrics.csv: cannot write: File too large"));
  CHECK(beside(dir, "fresh").empty());  // not a scenarios.csv alone: nothing

  const std::string old = dir + "/old";
  REQUIRE(test::run_cli_child(with(kEvaluate, old)).exit_code == 0);
  const auto before = tree(old);
  REQUIRE(before.count("scenarios.csv") == 1);
  test::write_text(old + "/notes.txt", "mine");
  auto again = test::run_cli_child(with({"evaluate", "studies/robust-pendulum.toml", "--set", "horizon=1.5",
                                         "--no-report", "--out"}, old), full);
  CHECK(again.exit_code == 1);
  auto after = tree(old);
  CHECK(after["notes.txt"] == "mine");
  after.erase("notes.txt");
  CHECK(after == before);
  CHECK(beside(dir, "old") == std::vector<std::string>{"old"});

  // A failed move while committing into the existing folder: undone, the old set stays.
  test::ChildOptions failing;
  failing.environment = {"SMCTUNE_DEBUG_FAIL_COMMIT=4"};
  run = test::run_cli_child(with({"evaluate", "studies/robust-pendulum.toml", "--set", "horizon=1.5", "--no-report",
                                  "--out"}, old), failing);
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains(old + ": cannot commit the result set"));
  after = tree(old);
  after.erase("notes.txt");
  CHECK(after == before);
  CHECK(beside(dir, "old") == std::vector<std::string>{"old"});
  fs::remove_all(dir);
}

TEST_CASE("result sets: tune on a full device never leaves a history.csv without its tuned.json",
          "[faults][atomic][cli][tune]") {
  const std::string dir = test::temporary_directory("result-tune");
  test::write_text(dir + "/s.toml", test::small_tune_study(10, 0));
  test::ChildOptions full;
  full.file_size_limit = 16 * 1024;  // the log (7 kB), history.csv and comparison.csv fit, tuned.json (55 kB) does not
  const auto run = test::run_cli_child({"tune", dir + "/s.toml", "--quiet", "--no-report", "--out", dir + "/out"}, full);
  INFO(run.err);
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains("/tuned.json: cannot write: File too large"));
  CHECK(beside(dir + "/out", "").size() == 1);  // the checkpoint log alone: --resume continues from it
  CHECK(fs::exists(dir + "/out/evaluations.log"));
  CHECK(beside(dir, "out") == std::vector<std::string>{"out"});
  fs::remove_all(dir);
}

TEST_CASE("report: a tuned.json whose gain breaks its rule, or a garbage CSV, is refused with exit 2",
          "[report][cli][tune]") {
  const std::string dir = test::temporary_directory("report-checks");
  test::write_text(dir + "/s.toml", test::small_tune_study(10, 0));
  REQUIRE(test::run_cli_child({"tune", dir + "/s.toml", "--quiet", "--out", dir + "/run"}).exit_code == 0);
  const auto good = tree(dir + "/run");
  const auto copy = [&](const std::string& name) {
    fs::copy(dir + "/run", dir + "/" + name, fs::copy_options::recursive);
    return dir + "/" + name;
  };
  const auto replace = [](const std::string& file, const std::string& from, const std::string& to) {
    std::string text = slurp(file);
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    test::write_text(file, text);
  };
  const auto refused = [&](const std::string& folder, const std::vector<std::string>& parts) {
    const auto before = tree(folder);
    const auto r = test::run_cli_child({"report", folder});
    INFO(r.err);
    CHECK(r.exit_code == 2);
    for (const auto& p : parts) CHECK_THAT(r.err, Contains(p));
    CHECK(tree(folder) == before);  // nothing written
  };
  const auto edit_json = [](const std::string& file, const auto& change) {
    nlohmann::json j = nlohmann::json::parse(slurp(file));
    change(j);
    test::write_text(file, j.dump(2) + "\n");
  };
  std::string bad = copy("negative-k");
  edit_json(bad + "/tuned.json", [](nlohmann::json& j) { j["gains"]["k"] = -5.0; });
  refused(bad, {bad + "/tuned.json: key 'gains.k': rule k > 0, got -5"});
  bad = copy("garbage-comparison");
  test::write_text(bad + "/comparison.csv", slurp(bad + "/comparison.csv") + "garbage\n");
  refused(bad, {bad + "/comparison.csv:", ": corrupt: 1 columns, the header has 15"});
  bad = copy("word-in-comparison");
  replace(bad + "/comparison.csv", "settling_time_x1,mean,lower,s,,", "settling_time_x1,mean,lower,s,oops,");
  refused(bad, {bad + "/comparison.csv:2: corrupt: column 'Ts': rule a number or empty, got 'oops'"});
  bad = copy("law-a-number");
  edit_json(bad + "/tuned.json", [](nlohmann::json& j) { j["law"] = 3; });
  refused(bad, {bad + ": corrupt run folder: a JSON field of the wrong type"});
  bad = copy("history-a-directory");
  fs::remove(bad + "/history.csv");
  fs::create_directories(bad + "/history.csv");
  refused(bad, {bad + "/history.csv: rule a regular file, got a directory"});
  // The good folder's report is rebuilt as one set.
  const auto r = test::run_cli_child({"report", dir + "/run"});
  INFO(r.err);
  CHECK(r.exit_code == 0);
  const auto rebuilt = tree(dir + "/run");
  CHECK(rebuilt.size() == good.size());
  CHECK(rebuilt.at("report.md") == good.at("report.md"));
  CHECK(rebuilt.at("tuned.json") == good.at("tuned.json"));
  CHECK(beside(dir, "run") == std::vector<std::string>{"run"});
  fs::remove_all(dir);
}
