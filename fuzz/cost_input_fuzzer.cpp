// libFuzzer target: the stdin of `smctune cost` (src/report/cost_input.hpp), read as the
// verb reads it: line by line with read_cost_line(), empty and '#' lines skipped, every
// other line through parse_unit_box_line().
//
// The input's first byte gives the dimension n (1 + byte % 8); the rest is stdin.
// Expected: the decisions, or a StudyError "stdin:<line>: ..." (fuzz_support.hpp: any
// other exception, a crash or a sanitizer report is a finding). Properties on what is
// accepted:
//   - the lines read, joined with newlines, are the input up to the point reached (the
//     reader neither drops nor invents bytes);
//   - every accepted line holds exactly n numbers, each in [0, 1];
//   - each number printed with %a and read back is the same double (the box is exact);
//   - a refusal's message is short (at most 64 characters of a token are echoed).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "report/cost_input.hpp"
#include "util/study_error.hpp"

namespace {

[[noreturn]] void property_broken(const char* what) {
  std::fprintf(stderr, "cost_input fuzzer: property broken: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t n = 1 + data[0] % 8;
  const std::string input(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::istringstream in(input);
  std::string seen;
  long line = 0;
  static std::string buffer;  // kept between inputs, as the verb keeps it between lines
  try {
    while (const auto text = smctune::read_cost_line(in, line + 1, buffer)) {
      ++line;
      seen += *text + "\n";
      const std::size_t first = text->find_first_not_of(" \t\r");
      if (first == std::string::npos || (*text)[first] == '#') continue;
      const std::vector<double> y = smctune::parse_unit_box_line(*text, line, n);
      if (y.size() != n) property_broken("an accepted line has another count of numbers");
      for (const double v : y) {
        if (!(v >= 0.0 && v <= 1.0)) property_broken("an accepted number is outside [0, 1]");
        char buf[64];
        std::snprintf(buf, sizeof buf, "%a", v);
        if (smctune::parse_unit_box_line(buf, line, 1)[0] != v) property_broken("a number did not round-trip");
      }
    }
    // Everything read: the lines are the input (a last line may lack its newline).
    if (seen != input && seen != input + "\n") property_broken("the lines read are not the input");
  } catch (const smctune::StudyError& e) {
    if (std::string_view(e.what()).size() > 512) property_broken("a refusal echoes too much");
    // `seen` ends with a newline even when the refused line was the last and had none.
    if ((input + "\n").compare(0, seen.size(), seen) != 0)
      property_broken("the lines read before a refusal are not the input");
  }
  return 0;
}
