// libFuzzer target: the reader of a tuning run's checkpoint, evaluations.log
// (src/report/evaluation_log.hpp), as `smctune tune --resume` reads it.
//
// The input is the content of the log file, read with parse_evaluation_log() (what
// read_evaluation_log() does after reading the file; no file is written, so the
// target runs at parsing speed). Expected: the records or a StudyError naming
// file:line. Anything else is a finding (fuzz_support.hpp). Property checked on every
// accepted log: its records written again with format_evaluation_record() read back to
// the same bits (the resume cache is exact).
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "util/study_error.hpp"
#include "report/evaluation_log.hpp"

namespace {

// Bit-identical, except that NaNs compare by sign only (%a prints "nan" / "-nan": a
// payload written by hand as nan(0x...) is not something the log writer produces).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) && std::isnan(b[i]) && std::signbit(a[i]) == std::signbit(b[i])) continue;
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  }
  return true;
}

[[noreturn]] void property_broken(const char* what) {
  std::fprintf(stderr, "evaluation_log fuzzer: property broken: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::vector<smctune::EvaluationRecord> records;
  try {
    records = smctune::parse_evaluation_log(input, "evaluations.log");
  } catch (const smctune::StudyError&) {
    return 0;  // the documented refusal of a corrupt log
  }
  // Round trip: the same header, the records formatted again.
  std::size_t header_end = 0;
  for (int line = 0; line < 3; ++line) header_end = input.find('\n', header_end) + 1;
  std::string again(input.substr(0, header_end));
  for (const auto& r : records) again += smctune::format_evaluation_record(r);
  std::vector<smctune::EvaluationRecord> reread;
  try {
    reread = smctune::parse_evaluation_log(again, "again.log");
  } catch (const smctune::StudyError&) {
    property_broken("a re-formatted accepted log is refused");
  }
  if (reread.size() != records.size()) property_broken("record count changed");
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& a = records[i];
    const auto& b = reread[i];
    if (a.index != b.index || a.stage != b.stage || !same_bits(a.decision, b.decision) ||
        !same_bits({a.cost}, {b.cost}) || !same_bits(a.objectives, b.objectives))
      property_broken("a record did not round-trip bit for bit");
  }
  return 0;
}
