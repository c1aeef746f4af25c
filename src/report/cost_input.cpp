#include "report/cost_input.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "util/study_error.hpp"

namespace smctune {
namespace {

[[noreturn]] void refuse(long line, const std::string& what) {
  throw StudyError("stdin:" + std::to_string(line) + ": " + what);
}

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

}  // namespace

std::string echoed_token(std::string_view token) {
  constexpr std::size_t shown = 64;
  if (token.size() <= shown) return std::string(token);
  return std::string(token.substr(0, shown)) + "... (" + std::to_string(token.size()) + " characters)";
}

std::optional<std::string> read_cost_line(std::istream& in, long line_number, std::string& buffer) {
  // istream::getline into a buffer one byte longer than the limit: a line of up to
  // max_cost_line_bytes bytes is read whole; a longer one stops there with failbit and
  // is refused, so no line is held beyond the limit.
  if (buffer.size() < max_cost_line_bytes + 1) buffer.resize(max_cost_line_bytes + 1);
  in.getline(buffer.data(), static_cast<std::streamsize>(max_cost_line_bytes + 1));
  const auto got = static_cast<std::size_t>(in.gcount());
  if (in.bad()) throw std::runtime_error("stdin:" + std::to_string(line_number) + ": read error");
  if (in.fail() && !in.eof())
    refuse(line_number, "a line of at most " + std::to_string(max_cost_line_bytes) + " bytes, got more");
  if (in.eof() && got == 0) return std::nullopt;
  // gcount counts the newline when one ended the line (it is not stored).
  const bool ended_by_newline = !in.eof();
  std::string line(buffer.data(), ended_by_newline ? got - 1 : got);
  if (in.eof()) in.clear(std::ios::eofbit);  // a last line without a newline: taken, then the end
  return line;
}

std::vector<double> parse_unit_box_line(std::string_view text, long line, std::size_t dimension) {
  std::vector<double> y;
  std::size_t pos = 0;
  while (pos < text.size()) {
    while (pos < text.size() && blank(text[pos])) ++pos;
    if (pos == text.size()) break;
    std::size_t end = pos;
    while (end < text.size() && !blank(text[end])) ++end;
    const std::string token(text.substr(pos, end - pos));
    pos = end;
    // strtod reads decimal and hexadecimal floating point and sets ERANGE both on
    // overflow (±HUGE_VAL) and on underflow (the nearest double: 0 or a subnormal,
    // which is the number meant); only the first is outside the box.
    errno = 0;
    char* stop = nullptr;
    const double v = std::strtod(token.c_str(), &stop);
    if (stop == token.c_str() || stop != token.c_str() + token.size())
      refuse(line, "'" + echoed_token(token) + "' is not a number");
    const bool overflow = errno == ERANGE && std::isinf(v);
    if (overflow || !(std::isfinite(v) && v >= 0.0 && v <= 1.0))
      refuse(line, echoed_token(token) + " is outside the unit box [0, 1] of the search space");
    y.push_back(v);
  }
  if (y.size() != dimension)
    refuse(line, std::to_string(y.size()) + " numbers, expected " + std::to_string(dimension) +
                     " (the dimension of the search space)");
  return y;
}

}  // namespace smctune
