// Bounded input (docs/study-inheritance.md "Bounded input", docs/cli.md): every input
// the probe of issue 21 used to crash, hang or escape with is refused, end to end, with
// exit code 2, a message naming the place and the rule, promptly, and nothing written.
// The limits are the library's constants, so each test goes exactly one past them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>

#include "report/cost_input.hpp"
#include "report/evaluation_log.hpp"
#include "study/study.hpp"
#include "study/study_bounds.hpp"
#include "util/study_error.hpp"
#include "support/child_process.hpp"
#include "support/cli_runner.hpp"
#include "support/small_tune_study.hpp"

using namespace smctune;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// `part` repeated `n` times, joined by '.'.
std::string dotted(std::size_t n, const std::string& part = "a") {
  std::string out = part;
  for (std::size_t i = 1; i < n; ++i) out += "." + part;
  return out;
}

// smctune <arguments>, timed; a refusal must come within 10 s.
struct TimedRun {
  test::CliRun run;
  double seconds;
};
TimedRun timed(const std::vector<std::string>& arguments, const test::ChildOptions& options = {}) {
  const auto start = std::chrono::steady_clock::now();
  test::CliRun run = test::run_cli_child(arguments, options);
  return {run, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

void check_refused(const TimedRun& r, const std::vector<std::string>& parts) {
  INFO(r.run.err);
  CHECK(r.run.exit_code == 2);
  CHECK(r.seconds < 10.0);
  CHECK_THAT(r.run.err, Contains("smctune: refused: "));
  for (const auto& p : parts) CHECK_THAT(r.run.err, Contains(p));
  CHECK(r.run.err.size() < 2000);  // never the whole input echoed
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST_CASE("bounded input: a dotted key one level deeper than the limit is refused before the TOML parser",
          "[bounds][study]") {
  const std::string dir = test::temporary_directory("bounds-dotted");
  const std::string deep = dir + "/deep.toml";
  test::write_text(deep, dotted(max_study_nesting + 1) + " = 1\n[study]\nname = \"deep\"\n");
  check_refused(timed({"simulate", deep, "--out", dir + "/out"}),
                {deep + ":1:1: key 'a.a.a", "rule a key path at most 64 deep", "got a key path 65 deep"});
  CHECK_FALSE(fs::exists(dir + "/out"));
  // At the limit the pre-scan lets it through; the study's own rules then refuse the
  // unknown section (another message: the limit is exactly max_study_nesting).
  test::write_text(deep, dotted(max_study_nesting) + " = 1\n[study]\nname = \"deep\"\n");
  CHECK_THROWS_WITH(load_study(deep), Contains("known sections"));
  // Under a [table] header the header's parts count too: [study] + 64 parts is 65.
  test::write_text(deep, "[study]\nname = \"deep\"\n" + dotted(max_study_nesting) + " = 1\n");
  CHECK_THROWS_WITH(load_study(deep), Contains(deep + ":3:1:") && Contains("got a key path 65 deep"));
  // The probe's 50 000 levels (about 100 kB): refused at once, no stack overflow.
  test::write_text(deep, dotted(50000) + " = 1\n");
  check_refused(timed({"simulate", deep}), {deep + ":1:1: key 'a.a.a", "got a key path 50000 deep"});
  fs::remove_all(dir);
}

TEST_CASE("bounded input: a table header deeper than the limit, or a header and a dotted key together, is refused",
          "[bounds][study]") {
  const std::string dir = test::temporary_directory("bounds-header");
  const std::string deep = dir + "/deep.toml";
  test::write_text(deep, "[" + dotted(max_study_nesting + 1) + "]\n");
  check_refused(timed({"simulate", deep}), {deep + ":1:2: key 'a.a", "got a key path 65 deep"});
  test::write_text(deep, "[" + dotted(50000) + "]\nx = 1\n");
  check_refused(timed({"simulate", deep}), {deep + ":1:2: key 'a.a", "got a key path 50000 deep"});
  // [[array of tables]] counts one more; a dotted key under a header adds its parts;
  // quoted parts count like bare ones; inline tables and arrays nest.
  for (const auto& [text, where] : std::vector<std::pair<std::string, std::string>>{
           {"[" + dotted(40) + "]\n" + dotted(25, "\"b.c\"") + " = 1\n", ":2:1:"},
           {"[[" + dotted(64) + "]]\n", ":1:3:"},
           {"x = " + std::string(65, '[') + std::string(65, ']') + "\n", ":1:"},
           {"x = { " + dotted(32) + " = { " + dotted(33) + " = 1 } }\n", ":1:"},
           {"s = \"\"\"a.b.\n\"\"\"\n[" + dotted(65, "'q'") + "]\n", ":3:2:"}}) {
    test::write_text(deep, text);
    CHECK_THROWS_WITH(load_study(deep), Contains(deep + where) && Contains("rule a key path at most 64 deep"));
  }
  // Strings and comments that look deep are not keys.
  test::write_text(deep, "[study]\nname = \"ok\"\ndescription = '''" + dotted(200) + "''' # " + dotted(200) +
                             "\n# " + dotted(500) + "\n");
  CHECK(load_study(deep).name == "ok");
  fs::remove_all(dir);
}

TEST_CASE("bounded input: the nesting pre-scan keeps in step with TOML's strings, comments, arrays and tables",
          "[bounds][study]") {
  // Each snippet is valid TOML with shallow keys: the pre-scan accepts it; the same
  // snippet followed by a top-level key 65 deep is refused at that key's line, so the
  // scan did not lose its place inside the snippet.
  const std::vector<std::string> snippets = {
      "s = \"a.b.c # not a comment \\\" still a string\"\n",
      "s = 'C:\\path\\with.dots'\n",
      "s = \"\"\"\nmulti \"quoted\" \"\" line a.b.c = 1\n[not.a.header]\n\"\"\"\n",
      "s = \"\"\"ends with quotes\"\"\"\"\"\n",
      "s = '''\nliteral a.b.c \\ ''\n'''\n",
      "s = \"\"\"\\\n  line continuation\"\"\"\n",
      "a = [\n  1, # a comment with [ and {\n  [2, 3],\n  { x = 1, y.z = [4] },\n]\n",
      "t = { a = { b = 1 }, c = [ { d = 2 } ], e = {} }\n",
      "d = 1979-05-27 07:32:00Z\nf = 1e3\nh = 0x1F\ng = +inf\n",
      "\"quoted.key\".'other.key' = 1\n",
      "crlf = 1\r\nz = 2\r\n",
      "\xEF\xBB\xBF" "bom = 1\n",
      "empty = []\nnested = [[], [[]]]\n",
  };
  for (const auto& snippet : snippets) {
    INFO(snippet);
    CHECK_NOTHROW(check_study_text_bounds(snippet, "s.toml"));
    const auto lines = std::count(snippet.begin(), snippet.end(), '\n');
    CHECK_THROWS_WITH(check_study_text_bounds(snippet + dotted(max_study_nesting + 1) + " = 1\n", "s.toml"),
                      Contains("s.toml:" + std::to_string(lines + 1) + ":1: key 'a.a") &&
                          Contains("got a key path 65 deep"));
  }
  // After a [table] header the key is one level deeper: 64 parts under [x] are 65.
  for (const std::string header : {"[ table . \"sub.part\" ]  # comment\n", "[[aot]]\nx = 1\n[[aot]]\n"}) {
    INFO(header);
    CHECK_NOTHROW(check_study_text_bounds(header + dotted(max_study_nesting - 2) + " = 1\n", "s.toml"));
    CHECK_THROWS_WITH(check_study_text_bounds(header + dotted(max_study_nesting) + " = 1\n", "s.toml"),
                      Contains("rule a key path at most 64 deep"));
  }
}

TEST_CASE("bounded input: --set values are scanned like a file", "[bounds][study]") {
  Study study = load_study(fs::path(SMCTUNE_SOURCE_DIR) / "studies/paper-pendulum.toml");
  CHECK_THROWS_WITH(apply_override(study, "k={" + dotted(70) + "=1}"),
                    Contains("--set k={a.a") && Contains("rule a key path at most 64 deep"));
}

TEST_CASE("bounded input: a study file larger than the limit is refused", "[bounds][study]") {
  const std::string dir = test::temporary_directory("bounds-size");
  const std::string big = dir + "/big.toml";
  test::write_text(big, "[study]\nname = \"big\"\n" + std::string(max_study_file_bytes, '#') + "\n");
  check_refused(timed({"simulate", big}), {big + ": study file: rule at most 1048576 bytes, got "});
  fs::remove_all(dir);
}

TEST_CASE("bounded input: an extends chain one file longer than the limit is refused, one at the limit runs",
          "[bounds][study][extends]") {
  const std::string dir = test::temporary_directory("bounds-chain");
  // f0 extends f1 extends ... extends f<n - 1>: a chain of n files.
  const auto chain = [&](std::size_t n) {
    for (std::size_t i = 0; i + 1 < n; ++i)
      test::write_text(dir + "/f" + std::to_string(i) + ".toml",
                       "[study]\nextends = \"f" + std::to_string(i + 1) + ".toml\"\n[simulation]\nhorizon = 0.5\n");
    test::write_text(dir + "/f" + std::to_string(n - 1) + ".toml", "[controller]\nlaws = [\"fprl\"]\n");
  };
  chain(max_extends_chain);
  const Study ok = load_study(dir + "/f0.toml");
  CHECK(ok.files.size() == max_extends_chain);
  CHECK(ok.laws.size() == 1);
  chain(max_extends_chain + 1);
  const std::string last_link = dir + "/f" + std::to_string(max_extends_chain - 1) + ".toml:2:11: key 'study.extends'";
  check_refused(timed({"simulate", dir + "/f0.toml", "--out", dir + "/out"}),
                {last_link, "rule a chain of at most 32 study files", "(file 33 of the chain)"});
  CHECK_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}

TEST_CASE("bounded input: a STUDY that is a device, a directory or a FIFO is refused, never read as empty",
          "[bounds][study]") {
  const std::string dir = test::temporary_directory("bounds-special");
  check_refused(timed({"simulate", "/dev/zero"}), {"/dev/zero: study file: rule a regular file, got a character device"});
  check_refused(timed({"simulate", dir}), {dir + ": study file: rule a regular file, got a directory"});
  const std::string fifo = dir + "/fifo.toml";
  REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  check_refused(timed({"simulate", fifo}), {fifo + ": study file: rule a regular file, got a FIFO"});  // no writer: no wait
  check_refused(timed({"simulate", dir + "/none.toml"}), {"none.toml: study file: rule a readable file, got No such file"});
  // The same for a base: the extends line is named with the reason.
  test::write_text(dir + "/s.toml", "[study]\nextends = \"fifo.toml\"\n");
  check_refused(timed({"simulate", dir + "/s.toml"}), {dir + "/s.toml:2:11: key 'study.extends'", "got a FIFO"});
  test::write_text(dir + "/s.toml", "[study]\nextends = \"/dev/zero\"\n");
  check_refused(timed({"simulate", dir + "/s.toml"}), {"rule a readable study file", "got a character device"});
  test::write_text(dir + "/s.toml", "[study]\nextends = \".\"\n");
  check_refused(timed({"simulate", dir + "/s.toml"}), {"got a directory"});
  // A read that fails (EIO: /proc/self/mem is a regular file whose offset 0 is not
  // mapped) is an error, never an empty study or base.
  check_refused(timed({"simulate", "/proc/self/mem"}),
                {"/proc/self/mem: study file: rule a readable file, got read error: Input/output error"});
  test::write_text(dir + "/s.toml", "[study]\nextends = \"/proc/self/mem\"\n");
  check_refused(timed({"simulate", dir + "/s.toml"}),
                {dir + "/s.toml:2:11: key 'study.extends'", "got read error: Input/output error"});
  fs::remove_all(dir);
}

TEST_CASE("study names: a name is one folder under results/, anything else is refused at its line",
          "[bounds][study][names]") {
  const std::string dir = test::temporary_directory("bounds-name");
  const std::string study = dir + "/s.toml";
  for (const std::string& name : std::vector<std::string>{"../../escaped", "..", ".", "a/b", "a\\\\b", ".hidden", "",
                                                          "with space", std::string(129, 'n')}) {
    INFO(name);
    test::write_text(study, "[study]\nname = \"" + name + "\"\n[simulation]\nhorizon = 0.5\n");
    check_refused(timed({"simulate", study}), {study + ":2:8: key 'study.name'", "rule a study name: 1 to 128 characters"});
  }
  CHECK_FALSE(fs::exists(fs::path(SMCTUNE_SOURCE_DIR) / "../../escaped"));
  CHECK_FALSE(fs::exists(fs::path(SMCTUNE_SOURCE_DIR) / "results/a"));
  for (const std::string& name : std::vector<std::string>{"robust-pendulum", "a.b_c-1", std::string(128, 'n')}) {
    test::write_text(study, "[study]\nname = \"" + name + "\"\n");
    CHECK(load_study(study).name == name);
  }
  // A study without a name is named after its file, which must then make a name.
  test::write_text(dir + "/.hidden.toml", "[simulation]\nhorizon = 0.5\n");
  check_refused(timed({"simulate", dir + "/.hidden.toml"}), {"key 'study.name'", "named after its file", "\".hidden\""});
  fs::remove_all(dir);
}

TEST_CASE("command line: --out '' and a --seed or --scenario-seed outside 0 <= S <= 2^63 - 1 are refused with exit 2", "[bounds][cli]") {
  const std::string dir = test::temporary_directory("bounds-options");
  const std::string empty_out = "--out: rule a non-empty directory path, got ''";
  const std::string seed_rule = "--seed: key 'tune.seed': rule an integer 0 <= seed <= 9223372036854775807, got '";
  const std::string sim = "studies/paper-pendulum.toml";
  for (const auto& [args, message] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"simulate", sim, "--out", ""}, empty_out},
           {{"reproduce", "--out", ""}, empty_out},
           {{"simulate", sim, "--seed", "-1", "--out", dir + "/out"}, seed_rule + "-1'"},
           {{"simulate", sim, "--seed", "9223372036854775808", "--out", dir + "/out"}, seed_rule + "9223372036854775808'"},
           {{"simulate", sim, "--seed", "99999999999999999999", "--out", dir + "/out"}, seed_rule + "99999999999999999999'"},
           {{"simulate", sim, "--seed", "1e3", "--out", dir + "/out"}, seed_rule + "1e3'"},
           {{"simulate", sim, "--scenario-seed", "-1", "--out", dir + "/out"},
            "--scenario-seed: key 'scenarios.seed': rule an integer 0 <= seed <= 9223372036854775807, got '-1'"}}) {
    const TimedRun r = timed(args);
    INFO(r.run.err);
    CHECK(r.run.exit_code == 2);
    CHECK(r.seconds < 10.0);
    CHECK_THAT(r.run.err, Contains(message));
  }
  CHECK_FALSE(fs::exists(dir + "/out"));
  const TimedRun ok = timed({"simulate", "studies/paper-pendulum.toml", "--set", "horizon=0.2", "--seed",
                             "9223372036854775807", "--out", dir + "/out"});
  INFO(ok.run.err);
  CHECK(ok.run.exit_code == 0);
  fs::remove_all(dir);
}

TEST_CASE("cost input: a huge token is echoed shortened, 1e-400 is a number, over-long lines are refused",
          "[bounds][cost]") {
  CHECK(parse_unit_box_line("1e-400 0.5", 1, 2) == std::vector<double>{0.0, 0.5});
  CHECK(parse_unit_box_line("1e-310", 1, 1)[0] > 0.0);  // a subnormal, kept
  CHECK_THROWS_WITH(parse_unit_box_line("1e400", 3, 1), Contains("stdin:3: 1e400 is outside the unit box"));
  CHECK(parse_unit_box_line("-1e-400", 1, 1)[0] == 0.0);  // -0: a number, in the box
  const std::string huge(100000, 'x');
  try {
    parse_unit_box_line(huge, 7, 1);
    FAIL("accepted");
  } catch (const StudyError& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Contains("stdin:7: '" + std::string(64, 'x') + "... (100000 characters)' is not a number"));
    CHECK(m.size() < 200);
  }
  std::istringstream lines("0.5\n" + std::string(max_cost_line_bytes, ' ') + "\n" + std::string(max_cost_line_bytes + 1, ' '));
  std::string buffer;
  CHECK(read_cost_line(lines, 1, buffer) == std::optional<std::string>("0.5"));
  CHECK(read_cost_line(lines, 2, buffer)->size() == max_cost_line_bytes);
  CHECK_THROWS_WITH(read_cost_line(lines, 3, buffer), Contains("stdin:3: a line of at most 1048576 bytes"));
  std::istringstream last("0.25");
  CHECK(read_cost_line(last, 1, buffer) == std::optional<std::string>("0.25"));
  CHECK_FALSE(read_cost_line(last, 2, buffer));

  // End to end: the probe's inputs.
  const std::string dir = test::temporary_directory("bounds-cost");
  test::write_text(dir + "/s.toml", test::small_tune_study(10, 0));
  test::write_text(dir + "/huge.txt", std::string(1000000, '7') + "x 0.5 0.5 0.5\n");
  test::ChildOptions in;
  in.stdin_path = dir + "/huge.txt";
  check_refused(timed({"cost", dir + "/s.toml"}, in), {"stdin:1: '7777", "(1000001 characters)' is not a number"});
  test::write_text(dir + "/tiny.txt", "1e-400 0.5 0.5 0.5\n");
  in.stdin_path = dir + "/tiny.txt";
  const TimedRun tiny = timed({"cost", dir + "/s.toml"}, in);
  INFO(tiny.run.err);
  CHECK(tiny.run.exit_code == 0);
  CHECK(std::count(tiny.run.out.begin(), tiny.run.out.end(), '\n') == 2);  // the header and one point
  in.stdin_path = "/dev/zero";  // a line that never ends
  check_refused(timed({"cost", dir + "/s.toml"}, in), {"stdin:1: a line of at most 1048576 bytes, got more"});
  fs::remove_all(dir);
}

TEST_CASE("evaluation logs: --resume refuses a log that is a device or larger than the limit, before reading it",
          "[bounds][tune]") {
  const std::string dir = test::temporary_directory("bounds-log");
  test::write_text(dir + "/s.toml", test::small_tune_study(10, 0));
  fs::create_directories(dir + "/out");
  const std::string log = dir + "/out/evaluations.log";
  for (const char* device : {"/dev/full", "/dev/zero"}) {
    fs::remove(log);
    fs::create_symlink(device, log);
    check_refused(timed({"tune", dir + "/s.toml", "--resume", "--quiet", "--out", dir + "/out"}),
                  {log + ": evaluation log: rule a regular file, got a character device"});
    CHECK(entries(dir + "/out") == 1);
  }
  fs::remove(log);
  {
    std::ofstream sparse(log);  // a sparse file one byte over the limit: nothing is read
  }
  fs::resize_file(log, max_evaluation_log_bytes + 1);
  check_refused(timed({"tune", dir + "/s.toml", "--resume", "--quiet", "--out", dir + "/out"}),
                {log + ": evaluation log: rule at most 1073741824 bytes, got 1073741825 bytes"});
  CHECK(entries(dir + "/out") == 1);
  fs::remove_all(dir);
}
