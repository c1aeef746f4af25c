// The evaluation log (report/evaluation_log.hpp): records round-trip bit for bit, a
// partial last line (a write cut by a kill) is dropped, and every kind of corruption is
// refused with a StudyError naming file:line and what is wrong there. The inputs the
// fuzzer found (fuzz/regressions/evaluation_log/) are refused the same way.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "util/study_error.hpp"
#include "support/cli_runner.hpp"
#include "report/evaluation_log.hpp"

using namespace smctune;
using Catch::Matchers::Contains;

namespace {

const std::string kHeader =
    "# smctune tune evaluation log v1\n# fingerprint 00000000000000ff\n# dimension 2 objectives a,b\n";

std::string record_line(long index, int stage, double y0, double y1, double cost, double a, double b) {
  return format_evaluation_record({index, stage, {y0, y1}, cost, {a, b}});
}

// The StudyError message of reading `text` as a log ("" when it reads).
std::string refusal(const std::string& text, const std::string& path) {
  test::write_text(path, text);
  try {
    (void)read_evaluation_log(path);
  } catch (const StudyError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("evaluation log: records round-trip bit for bit, a partial last line is dropped", "[evaluation_log]") {
  const std::string dir = test::temporary_directory("evlog");
  const std::string path = dir + "/evaluations.log";
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<EvaluationRecord> written = {{0, 0, {0.1, 1.0 / 3.0}, 2.5, {inf, -0.0}},
                                           {1, 1, {5e-324, 0.9999999999999999}, 1e300, {std::nan(""), 7.0}}};
  {
    EvaluationLog log(path, 0xff, 2, {"a", "b"}, false);
    for (const auto& r : written) log.append(r);
  }
  std::uint64_t fingerprint = 0;
  const auto read = read_evaluation_log(path, &fingerprint);
  CHECK(fingerprint == 0xff);
  REQUIRE(read.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(read[i].index == written[i].index);
    CHECK(read[i].stage == written[i].stage);
    CHECK(std::bit_cast<std::uint64_t>(read[i].cost) == std::bit_cast<std::uint64_t>(written[i].cost));
    for (std::size_t k = 0; k < 2; ++k) {
      CHECK(std::bit_cast<std::uint64_t>(read[i].decision[k]) == std::bit_cast<std::uint64_t>(written[i].decision[k]));
      if (std::isnan(written[i].objectives[k])) CHECK(std::isnan(read[i].objectives[k]));
      else CHECK(std::bit_cast<std::uint64_t>(read[i].objectives[k]) == std::bit_cast<std::uint64_t>(written[i].objectives[k]));
    }
  }
  // A kill in the middle of the third record's write(2): the two whole records remain.
  const std::string partial = kHeader + record_line(0, 0, 0.5, 0.5, 1.0, 1.0, 1.0) + "1 0 0x1p-1 0x1.";
  CHECK(refusal(partial, path).empty());
  CHECK(read_evaluation_log(path).size() == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("evaluation log: corruption is refused with file:line and the reason", "[evaluation_log][faults]") {
  const std::string dir = test::temporary_directory("evlog-corrupt");
  const std::string path = dir + "/evaluations.log";
  const std::string r0 = record_line(0, 0, 0.25, 0.75, 3.0, 1.0, 2.0);
  const std::string r1 = record_line(1, 0, 0.5, 0.5, 2.0, 1.0, 2.0);
  struct Case {
    const char* what;
    std::string text;
    int line;
    const char* reason;
  };
  const std::vector<Case> cases = {
      {"not a log", "hello\n", 1, "not a smctune evaluation log"},
      {"empty file", "", 1, "missing header"},
      {"fingerprint not hex", "# smctune tune evaluation log v1\n# fingerprint xyz\n# dimension 2 objectives a,b\n", 2,
       "# fingerprint <16 hexadecimal digits>"},
      {"header lines swapped", "# smctune tune evaluation log v1\n# dimension 2 objectives a,b\n# fingerprint 00000000000000ff\n",
       2, "fingerprint"},
      {"repeated header line (fuzz/regressions/evaluation_log/repeated-header-lines)",
       kHeader + "# fingerprint 0000000000000001\n" + r0, 4, "expected 7 fields, got 3"},
      {"negative dimension (fuzz/regressions/evaluation_log/negative-dimension)", "# smctune tune evaluation log v1\n# fingerprint 00000000000000ff\n# dimension -1 objectives a\n",
       3, "# dimension <n> objectives <names>"},
      {"huge dimension", "# smctune tune evaluation log v1\n# fingerprint 00000000000000ff\n# dimension 18446744073709551615 objectives a\n",
       3, "# dimension"},
      {"missing field", kHeader + r0 + "1 0 0x1p-1 0x1p-1 0x1p+1 0x1p+0\n", 5, "expected 7 fields, got 6"},
      {"not a number", kHeader + r0 + "1 0 0x1p-1 0x1p-1 0x1p+1 0x1p+0 two\n", 5, "not a number: 'two'"},
      {"index out of order", kHeader + r0 + r0, 5, "record index '0' out of order (expected 1)"},
      {"index not an integer", kHeader + "0x0 0 0x1p-1 0x1p-1 0x1p+1 0x1p+0 0x1p+0\n", 4, "record index '0x0'"},
      {"negative stage", kHeader + "0 -1 0x1p-1 0x1p-1 0x1p+1 0x1p+0 0x1p+0\n", 4, "stage: expected a non-negative integer"},
      {"NaN cost (fuzz/regressions/evaluation_log/nan-cost)", kHeader + r0 + "1 0 0x1p-1 0x1p-1 nan 0x1p+0 0x1p+0\n" + r1, 5, "cost: expected a finite number, got 'nan'"},
      {"blank line", kHeader + r0 + "\n" + r1, 5, "expected 7 fields, got 0"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    const std::string message = refusal(c.text, path);
    CHECK_THAT(message, Contains(path + ":" + std::to_string(c.line) + ": evaluation log: "));
    CHECK_THAT(message, Contains(c.reason));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("evaluation log: the fuzzer's findings are refused with file:line, never a crash", "[evaluation_log][fuzz]") {
  // Each input in fuzz/regressions/evaluation_log/ is a corrupt log the reader once
  // accepted (or overflowed on): each must now be a StudyError.
  const std::filesystem::path inputs = std::filesystem::path(SMCTUNE_SOURCE_DIR) / "fuzz" / "regressions" / "evaluation_log";
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(inputs)) {
    if (!entry.is_regular_file()) continue;
    INFO(entry.path());
    bool refused = false;
    try {
      (void)read_evaluation_log(entry.path());
    } catch (const StudyError& e) {
      refused = true;
      CHECK_THAT(std::string(e.what()), Contains(entry.path().string() + ":"));
      CHECK_THAT(std::string(e.what()), Contains(": evaluation log: "));
    }
    CHECK(refused);
    ++n;
  }
  CHECK(n >= 3);
}
