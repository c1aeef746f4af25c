#include "report/evaluation_log.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include "util/bounded_file.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

constexpr const char* kMagic = "# smctune tune evaluation log v1";

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

std::string hex64(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ",") + n;
  return out.empty() ? "-" : out;
}

struct ParsedLog {
  std::uint64_t fingerprint = 0;
  std::size_t dimension = 0;
  std::string objectives;
  std::vector<EvaluationRecord> records;
  std::size_t complete_bytes = 0;  // length of the prefix made of complete lines
};

[[noreturn]] void corrupt(const std::filesystem::path& path, std::size_t line, const std::string& what) {
  throw StudyError(path.string() + ":" + std::to_string(line) + ": evaluation log: " + what);
}

// A decimal integer in [0, max] written whole (no sign, no trailing text).
std::optional<std::uint64_t> whole_decimal(const std::string& t, std::uint64_t max) {
  if (t.empty() || t.size() > 19 || !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  const std::uint64_t v = std::strtoull(t.c_str(), nullptr, 10);
  if (v > max) return std::nullopt;
  return v;
}

// Largest dimension and objective count a log may declare (far above any [tune.free]).
constexpr std::uint64_t kMaxFields = 100000;

ParsedLog parse_log_text(std::string_view text, const std::filesystem::path& path) {
  ParsedLog log;
  std::size_t pos = 0, line_no = 0, objective_count = 0;
  bool have_header = false;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // partial last line (interrupted write): dropped
    const std::string line(text.substr(pos, end - pos));
    ++line_no;
    pos = end + 1;
    std::istringstream is(line);
    std::vector<std::string> tokens;
    for (std::string t; is >> t;) tokens.push_back(t);
    if (line_no == 1) {
      if (line != kMagic) corrupt(path, line_no, "not a smctune evaluation log (first line '" + line + "')");
    } else if (line_no == 2) {
      // # fingerprint <16 hex digits>
      const bool ok = tokens.size() == 3 && tokens[0] == "#" && tokens[1] == "fingerprint" && tokens[2].size() == 16 &&
                      std::all_of(tokens[2].begin(), tokens[2].end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
      if (!ok) corrupt(path, line_no, "expected '# fingerprint <16 hexadecimal digits>', got '" + line + "'");
      log.fingerprint = std::strtoull(tokens[2].c_str(), nullptr, 16);
    } else if (line_no == 3) {
      // # dimension <n> objectives <name,name,...> (or -)
      const auto n = tokens.size() == 5 ? whole_decimal(tokens[2], kMaxFields) : std::nullopt;
      const bool ok = n && tokens[0] == "#" && tokens[1] == "dimension" && tokens[3] == "objectives";
      if (!ok) corrupt(path, line_no, "expected '# dimension <n> objectives <names>', got '" + line + "'");
      log.dimension = static_cast<std::size_t>(*n);
      log.objectives = tokens[4];
      objective_count = log.objectives == "-" ? 0 : static_cast<std::size_t>(
          std::count(log.objectives.begin(), log.objectives.end(), ',') + 1);
      if (objective_count > kMaxFields) corrupt(path, line_no, "too many objectives");
      have_header = true;
    } else {
      // <index> <stage> <y_1> ... <y_n> <cost> <objective_1> ... <objective_m>
      if (tokens.size() != 3 + log.dimension + objective_count)
        corrupt(path, line_no, "expected " + std::to_string(3 + log.dimension + objective_count) + " fields, got " +
                                   std::to_string(tokens.size()));
      const auto real = [&](const std::string& t) {
        char* stop = nullptr;
        const double v = std::strtod(t.c_str(), &stop);
        if (stop == t.c_str() || *stop != '\0') corrupt(path, line_no, "not a number: '" + t + "'");
        return v;
      };
      EvaluationRecord r;
      const auto index = whole_decimal(tokens[0], static_cast<std::uint64_t>(std::numeric_limits<long>::max()));
      if (!index || *index != log.records.size())
        corrupt(path, line_no, "record index '" + tokens[0] + "' out of order (expected " +
                                   std::to_string(log.records.size()) + ")");
      const auto stage = whole_decimal(tokens[1], static_cast<std::uint64_t>(std::numeric_limits<int>::max()));
      if (!stage) corrupt(path, line_no, "stage: expected a non-negative integer, got '" + tokens[1] + "'");
      r.index = static_cast<long>(*index);
      r.stage = static_cast<int>(*stage);
      for (std::size_t i = 0; i < log.dimension; ++i) r.decision.push_back(real(tokens[2 + i]));
      r.cost = real(tokens[2 + log.dimension]);
      // The cost is what the optimiser was handed: never NaN or infinite.
      if (!std::isfinite(r.cost)) corrupt(path, line_no, "cost: expected a finite number, got '" + tokens[2 + log.dimension] + "'");
      for (std::size_t i = 0; i < objective_count; ++i) r.objectives.push_back(real(tokens[3 + log.dimension + i]));
      log.records.push_back(std::move(r));
    }
    log.complete_bytes = pos;
  }
  if (!have_header) corrupt(path, line_no + 1, "missing header (a log starts with three header lines)");
  return log;
}

ParsedLog parse_log(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_regular_file(path, max_evaluation_log_bytes);
  } catch (const FileReadError& e) {
    // A log that is a device (/dev/zero, /dev/full), a FIFO or a directory, or too large,
    // is refused before a byte is read; a read error is refused too, never an empty log.
    throw StudyError(path.string() + ": evaluation log: rule " + e.rule() + ", got " + e.found());
  }
  return parse_log_text(text, path);
}

void write_all(int fd, const std::string& text, const std::filesystem::path& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;  // SIGINT during the write: finish the record
      throw std::runtime_error(path.string() + ": write failed: " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string format_evaluation_record(const EvaluationRecord& r) {
  std::string line = std::to_string(r.index) + " " + std::to_string(r.stage);
  for (double v : r.decision) line += " " + hex(v);
  line += " " + hex(r.cost);
  for (double v : r.objectives) line += " " + hex(v);
  return line + "\n";
}

std::vector<EvaluationRecord> parse_evaluation_log(std::string_view text, const std::filesystem::path& path,
                                                   std::uint64_t* fingerprint) {
  ParsedLog log = parse_log_text(text, path);
  if (fingerprint) *fingerprint = log.fingerprint;
  return std::move(log.records);
}

std::vector<EvaluationRecord> read_evaluation_log(const std::filesystem::path& path, std::uint64_t* fingerprint) {
  ParsedLog log = parse_log(path);
  if (fingerprint) *fingerprint = log.fingerprint;
  return std::move(log.records);
}

EvaluationLog::EvaluationLog(const std::filesystem::path& path, std::uint64_t fingerprint, std::size_t dimension,
                             const std::vector<std::string>& objective_names, bool resume)
    : path_(path) {
  if (path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec)
      throw std::runtime_error(path.parent_path().string() + ": cannot create the output directory: " + ec.message());
  }
  const bool existing = resume && std::filesystem::exists(path);
  if (existing) {
    ParsedLog log = parse_log(path);
    if (log.fingerprint != fingerprint)
      throw StudyError(path.string() + ": --resume: the log was written by a different study, overrides, seed or "
                       "tune settings (fingerprint " + hex64(log.fingerprint) + ", this run " + hex64(fingerprint) + ")");
    if (log.dimension != dimension || log.objectives != joined(objective_names))
      throw StudyError(path.string() + ": --resume: the log's dimension or objectives differ from this run's");
    replay_ = std::move(log.records);
    // Drop a partial last line so the next record starts on a fresh line.
    std::filesystem::resize_file(path, log.complete_bytes);
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  } else {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  }
  if (fd_ < 0) throw std::runtime_error(path.string() + ": cannot open evaluation log: " + std::strerror(errno));
  if (!existing) {
    write_all(fd_,
              std::string(kMagic) + "\n# fingerprint " + hex64(fingerprint) + "\n# dimension " +
                  std::to_string(dimension) + " objectives " + joined(objective_names) + "\n",
              path_);
  }
}

EvaluationLog::~EvaluationLog() {
  if (fd_ >= 0) {
    ::fdatasync(fd_);
    ::close(fd_);
  }
}

void EvaluationLog::append(const EvaluationRecord& record) { write_all(fd_, format_evaluation_record(record), path_); }

void EvaluationLog::sync() {
  if (fd_ >= 0) ::fdatasync(fd_);
}

}  // namespace smctune
