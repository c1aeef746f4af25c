#include "report/evaluation_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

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

ParsedLog parse_log(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open evaluation log");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  ParsedLog log;
  std::size_t pos = 0, line_no = 0;
  bool have_header = false;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // partial last line (interrupted write): dropped
    const std::string line = text.substr(pos, end - pos);
    ++line_no;
    pos = end + 1;
    if (line_no == 1) {
      if (line != kMagic) corrupt(path, line_no, "not a smctune evaluation log (first line '" + line + "')");
      log.complete_bytes = pos;
      continue;
    }
    std::istringstream is(line);
    if (line.rfind("# fingerprint ", 0) == 0) {
      std::string tag, word, value;
      is >> tag >> word >> value;
      log.fingerprint = std::strtoull(value.c_str(), nullptr, 16);
      log.complete_bytes = pos;
      continue;
    }
    if (line.rfind("# dimension ", 0) == 0) {
      std::string tag, word, objectives_word;
      is >> tag >> word >> log.dimension >> objectives_word >> log.objectives;
      have_header = true;
      log.complete_bytes = pos;
      continue;
    }
    if (!have_header) corrupt(path, line_no, "record before the header");
    const std::size_t m = log.objectives == "-" ? 0 : static_cast<std::size_t>(
        std::count(log.objectives.begin(), log.objectives.end(), ',') + 1);
    std::vector<std::string> tokens;
    for (std::string t; is >> t;) tokens.push_back(t);
    if (tokens.size() != 3 + log.dimension + m)
      corrupt(path, line_no, "expected " + std::to_string(3 + log.dimension + m) + " fields, got " +
                                 std::to_string(tokens.size()));
    const auto real = [&](const std::string& t) {
      char* stop = nullptr;
      const double v = std::strtod(t.c_str(), &stop);
      if (stop == t.c_str() || *stop != '\0') corrupt(path, line_no, "not a number: '" + t + "'");
      return v;
    };
    EvaluationRecord r;
    r.index = std::strtol(tokens[0].c_str(), nullptr, 10);
    r.stage = static_cast<int>(std::strtol(tokens[1].c_str(), nullptr, 10));
    if (r.index != static_cast<long>(log.records.size()))
      corrupt(path, line_no, "record index " + tokens[0] + " out of order");
    for (std::size_t i = 0; i < log.dimension; ++i) r.decision.push_back(real(tokens[2 + i]));
    r.cost = real(tokens[2 + log.dimension]);
    for (std::size_t i = 0; i < m; ++i) r.objectives.push_back(real(tokens[3 + log.dimension + i]));
    log.records.push_back(std::move(r));
    log.complete_bytes = pos;
  }
  if (!have_header) corrupt(path, line_no, "missing header");
  return log;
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

std::vector<EvaluationRecord> read_evaluation_log(const std::filesystem::path& path, std::uint64_t* fingerprint) {
  ParsedLog log = parse_log(path);
  if (fingerprint) *fingerprint = log.fingerprint;
  return std::move(log.records);
}

EvaluationLog::EvaluationLog(const std::filesystem::path& path, std::uint64_t fingerprint, std::size_t dimension,
                             const std::vector<std::string>& objective_names, bool resume)
    : path_(path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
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
