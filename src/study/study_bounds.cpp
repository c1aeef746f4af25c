#include "study/study_bounds.hpp"

#include <vector>

#include "util/study_error.hpp"
#include "util/bounded_file.hpp"

namespace smctune {
namespace {

// The nesting rule as refusals print it.
std::string nesting_rule() {
  return "a key path at most " + std::to_string(max_study_nesting) +
         " deep (table header parts + dotted key parts + enclosing inline tables' key parts + enclosing arrays)";
}

// At most 64 characters of `text`, then "..." (refusals never echo a whole long key).
std::string shortened(std::string_view text) { return echoed_text(text); }

// A lexical pass over TOML text that tracks how deep every key path goes, without
// building anything and without recursion (an explicit stack of the open arrays and
// inline tables, at most max_study_nesting frames since each one adds a level). It
// follows TOML's grammar closely enough to count valid TOML exactly: basic, literal and
// multi-line strings and comments are skipped, table headers set the depth of the keys
// under them, inline tables and arrays nest. Anything it does not expect (text that is
// not TOML) is skipped one character at a time, never a line, so a deep key after it is
// still counted; the TOML parser then reports the syntax error.
class NestingScanner {
 public:
  NestingScanner(std::string_view text, std::string origin, bool with_position)
      : s_(text), origin_(std::move(origin)), with_position_(with_position) {}

  void run() {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;  // UTF-8 byte order mark
    enum class Expect { key, value, after_value } expect = Expect::key;
    std::size_t table_depth = 0;  // the parts of the current [table] header ([[x]]: + 1)
    std::size_t value_depth = 0;  // depth of the value being read (its key path)
    while (!done()) {
      const char c = peek();
      if (c == ' ' || c == '\t' || c == '\r') {
        advance();
        continue;
      }
      if (c == '#') {
        while (!done() && peek() != '\n') advance();
        continue;
      }
      if (c == '\n') {
        advance();
        if (frames_.empty()) expect = Expect::key;  // inside [ ] or { } a newline changes nothing
        continue;
      }
      const bool in_array = !frames_.empty() && !frames_.back().table;
      const bool in_table = !frames_.empty() && frames_.back().table;
      switch (expect) {
        case Expect::key: {
          if (frames_.empty() && c == '[') {
            table_depth = header();
            expect = Expect::after_value;
            break;
          }
          if (in_array) {
            expect = Expect::value;
            break;
          }
          if (in_table && c == '}') {  // {} or a trailing comma
            advance();
            frames_.pop_back();
            expect = Expect::after_value;
            break;
          }
          const std::size_t base = frames_.empty() ? table_depth : frames_.back().depth;
          const std::size_t parts = key(base);
          if (parts == 0) {
            advance();  // not a key: the parser's to refuse
            break;
          }
          blanks();
          if (peek() == '=') advance();
          value_depth = base + parts;
          expect = Expect::value;
          break;
        }
        case Expect::value:
          if (c == '"' || c == '\'') {
            string();
            expect = Expect::after_value;
          } else if (c == '[') {
            open(false, value_depth + 1);
            value_depth += 1;
          } else if (c == '{') {
            open(true, value_depth);
            expect = Expect::key;
          } else if (c == ']' && in_array) {  // [] or a trailing comma
            advance();
            frames_.pop_back();
            expect = Expect::after_value;
          } else {
            // A number, boolean or date: up to the next delimiter (a date may hold a space).
            while (!done() && peek() != ',' && peek() != ']' && peek() != '}' && peek() != '#' && peek() != '\n') advance();
            expect = Expect::after_value;
          }
          break;
        case Expect::after_value:
          if (c == ',' && !frames_.empty()) {
            advance();
            expect = in_table ? Expect::key : Expect::value;
            if (in_array) value_depth = frames_.back().depth;
          } else if ((c == ']' && in_array) || (c == '}' && in_table)) {
            advance();
            frames_.pop_back();
            if (!frames_.empty() && !frames_.back().table) value_depth = frames_.back().depth;
          } else {
            advance();  // not TOML here: the parser's to refuse
          }
          break;
      }
    }
  }

 private:
  struct Frame {
    bool table;         // an inline table { } (else an array [ ])
    std::size_t depth;  // depth of its members
  };

  bool done() const { return i_ >= s_.size(); }
  char peek(std::size_t k = 0) const { return i_ + k < s_.size() ? s_[i_ + k] : '\0'; }
  // One byte; columns count characters (a UTF-8 continuation byte starts none), as the
  // TOML parser's do.
  void advance() {
    const auto c = static_cast<unsigned char>(s_[i_++]);
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++column_;
    }
  }
  void blanks() {
    while (peek() == ' ' || peek() == '\t') advance();
  }
  static bool bare(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  }

  // A string at peek() (" or '): basic (escapes), literal, or either multi-line.
  void string() {
    const char q = peek();
    if (peek(1) == q && peek(2) == q) {
      for (int k = 0; k < 3; ++k) advance();
      while (!done()) {
        if (q == '"' && peek() == '\\') {
          advance();
          if (!done()) advance();
        } else if (peek() == q && peek(1) == q && peek(2) == q) {
          while (peek() == q) advance();  // up to two quotes may end the content
          return;
        } else {
          advance();
        }
      }
      return;
    }
    advance();
    while (!done() && peek() != '\n') {
      if (q == '"' && peek() == '\\') {
        advance();
        if (!done() && peek() != '\n') advance();
      } else if (peek() == q) {
        advance();
        return;
      } else {
        advance();
      }
    }
  }

  // A key of parts (bare or quoted) joined by dots, under `base` levels; returns its
  // part count (0: no key here). Refuses a key path deeper than max_study_nesting.
  std::size_t key(std::size_t base) {
    const std::size_t start = i_, line = line_, column = column_;
    std::size_t parts = 0;
    for (;;) {
      blanks();
      if (peek() == '"' || peek() == '\'') string();
      else if (bare(peek())) while (bare(peek())) advance();
      else break;
      ++parts;
      blanks();
      if (peek() != '.') break;
      advance();
    }
    if (base + parts > max_study_nesting)
      refuse(line, column, s_.substr(start, i_ - start), "a key path " + std::to_string(base + parts) + " deep");
    return parts;
  }

  // A [table] or [[array of tables]] header at peek(); returns the depth of its keys.
  std::size_t header() {
    advance();
    std::size_t base = 0;
    if (peek() == '[') {
      advance();
      base = 1;
    }
    const std::size_t depth = base + key(base);
    blanks();
    if (peek() == ']') advance();
    if (base == 1 && peek() == ']') advance();
    return depth;
  }

  void open(bool table, std::size_t depth) {
    if (depth > max_study_nesting)
      refuse(line_, column_, s_.substr(i_, 1), (table ? "an inline table " : "an array ") + std::to_string(depth) + " deep");
    advance();
    frames_.push_back({table, depth});
  }

  [[noreturn]] void refuse(std::size_t line, std::size_t column, std::string_view key, const std::string& got) const {
    const std::string at =
        with_position_ ? origin_ + ":" + std::to_string(line) + ":" + std::to_string(column) : origin_;
    throw StudyError(at + ": key '" + shortened(key) + "': rule " + nesting_rule() + ", got " + got);
  }

  std::string_view s_;
  std::string origin_;
  bool with_position_;
  std::size_t i_ = 0, line_ = 1, column_ = 1;
  std::vector<Frame> frames_;
};

}  // namespace

std::string echoed_text(std::string_view text, std::size_t shown) {
  if (text.size() <= shown) return std::string(text);
  return std::string(text.substr(0, shown)) + "... (" + std::to_string(text.size()) + " characters)";
}

void check_study_text_bounds(std::string_view text, const std::string& origin) {
  if (text.size() > max_study_file_bytes)
    throw StudyError(origin + ": study file: rule at most " + std::to_string(max_study_file_bytes) + " bytes, got " +
                     std::to_string(text.size()) + " bytes");
  NestingScanner(text, origin, true).run();
}

void check_override_value_bounds(std::string_view value_text, const std::string& at) {
  NestingScanner(value_text, at, false).run();
}

std::string read_study_file(const std::filesystem::path& path) {
  try {
    return read_regular_file(path, max_study_file_bytes);
  } catch (const FileReadError& e) {
    throw StudyError(path.string() + ": study file: rule " + e.rule() + ", got " + e.found());
  }
}

std::optional<std::string> study_name_violation(std::string_view name) {
  const auto allowed = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
  };
  bool ok = !name.empty() && name.size() <= 128 && name.front() != '.';
  for (const char c : name) ok = ok && allowed(c);
  if (ok) return std::nullopt;
  return std::string(study_name_rule);
}

}  // namespace smctune
