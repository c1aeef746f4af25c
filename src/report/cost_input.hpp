#pragma once
// The stdin of `smctune cost` (docs/cli.md "cost"): one decision per line, n numbers in
// [0, 1] separated by blanks; empty lines and lines starting with '#' are skipped by the
// caller. Bounded and strict:
//
//   - a line holds at most max_cost_line_bytes bytes (a longer one, or a stdin that never
//     ends a line such as /dev/zero, is refused at that line, not read whole);
//   - a token is a number as strtod reads it whole (decimal or hexadecimal floating
//     point); a value below the smallest normal double (1e-400, 1e-310) is a number: it
//     underflows to 0 or a subnormal, the nearest double, and is accepted; one beyond
//     the largest double (1e400) is outside [0, 1];
//   - a refusal echoes at most 64 characters of the token ("..." and its length after).
//
// Refusals: StudyError "stdin:<line>: <what>" (exit code 2).
#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace smctune {

/// Longest stdin line of `smctune cost`, in bytes: 1 MiB (a decision of n numbers takes
/// about 25 n bytes).
inline constexpr std::size_t max_cost_line_bytes = std::size_t{1} << 20;

/// The next line of `in` without its newline, nothing at the end of the input. Throws
/// StudyError "stdin:<line_number>: ..." for a line longer than max_cost_line_bytes and
/// std::runtime_error for a read error. `buffer`: the caller's, kept between calls (it
/// grows once to max_cost_line_bytes + 1 bytes, so no line costs more).
std::optional<std::string> read_cost_line(std::istream& in, long line_number, std::string& buffer);

/// The n = `dimension` numbers of one line, each in [0, 1]. Throws StudyError
/// "stdin:<line>: ..." naming the token (shortened) and the rule.
std::vector<double> parse_unit_box_line(std::string_view text, long line, std::size_t dimension);

/// `token` as a refusal echoes it: whole up to 64 characters, else its first 64, "..."
/// and its length.
std::string echoed_token(std::string_view token);

}  // namespace smctune
