#pragma once
// The append-only evaluation log of a tuning run (results/<study>/evaluations.log), its
// checkpoint: one line per cost evaluation, in evaluation order,
//
//   # smctune tune evaluation log v1
//   # fingerprint <16 hex digits>
//   # dimension <n> objectives <name,name,...>
//   <index> <stage> <y_1> ... <y_n> <cost> <objective_1> ... <objective_m>
//
// every number in C99 hexadecimal floating point ("%a"), which reads back to the same
// bits. Each record is one write(2) of a whole line to an O_APPEND descriptor, so a
// killed process leaves complete records plus at most one partial last line; opening
// for resume drops that partial line (truncating the file to the last newline).
//
// `--resume` replays the records as a cache, in order: the k-th evaluation of the new
// run must request the k-th logged point bit for bit (the same seed and settings make
// NLopt repeat its path), takes its logged cost, and is not re-simulated or re-logged.
// A log whose fingerprint (study, overrides, seed, tune settings) differs is refused.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tune/evaluation_checkpoint.hpp"
#include "util/seed_mixing.hpp"

namespace smctune {

class EvaluationLog final : public EvaluationCheckpoint {
 public:
  /// Opens `path` for appending. resume = false: truncates and writes the header.
  /// resume = true: reads the existing records (refusing a different fingerprint,
  /// dimension or objective list with StudyError), drops a partial last line, and
  /// appends after the last complete record; a missing file starts a fresh log.
  EvaluationLog(const std::filesystem::path& path, std::uint64_t fingerprint, std::size_t dimension,
                const std::vector<std::string>& objective_names, bool resume);
  ~EvaluationLog();
  EvaluationLog(const EvaluationLog&) = delete;
  EvaluationLog& operator=(const EvaluationLog&) = delete;

  /// Records read back for replay (empty unless resuming).
  const std::vector<EvaluationRecord>& replay() const override { return replay_; }

  /// Appends one record as a single write(2). Throws std::runtime_error on failure.
  void append(const EvaluationRecord& record) override;

  /// fdatasync(2): the records written so far survive a crash of the machine.
  void sync() override;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::vector<EvaluationRecord> replay_;
};

/// The fingerprint a log carries for the run described by `text` (study text, overrides,
/// seed, version): FNV-1a 64 from the basis 1469598103934665603, the value every log
/// written so far used, so those logs still resume.
constexpr std::uint64_t evaluation_log_fingerprint(std::string_view text) { return fnv1a64(text, 1469598103934665603ULL); }

/// Largest log `--resume` reads: 1 GiB (about a million evaluations of a 10-parameter
/// search with 30 objectives). A larger log, or one that is not a regular file (a
/// directory, a device such as /dev/zero or /dev/full, a FIFO), is refused with
/// StudyError "<path>: evaluation log: rule <rule>, got <what>" before a byte is read
/// (util/bounded_file.hpp); so is a read error (EIO): never an empty log.
inline constexpr std::size_t max_evaluation_log_bytes = std::size_t{1} << 30;

/// Reads a log's records (used by tests and by resume); a partial last line is ignored.
/// A corrupt log is refused with StudyError "<path>:<line>: evaluation log: <what>".
/// What is accepted is exactly what the writer writes: line 1 the magic line, line 2
/// "# fingerprint" and 16 hex digits, line 3 "# dimension <n> objectives <names|->"
/// (n <= 100000), then records with a decimal index equal to their position, a
/// non-negative decimal stage, exactly n + 1 + m numbers, and a finite cost (it is handed
/// to the optimiser on resume); objectives may be non-finite.
std::vector<EvaluationRecord> read_evaluation_log(const std::filesystem::path& path, std::uint64_t* fingerprint = nullptr);

/// The same on a log's text; `path` names it in refusals.
std::vector<EvaluationRecord> parse_evaluation_log(std::string_view text, const std::filesystem::path& path,
                                                   std::uint64_t* fingerprint = nullptr);

/// One record as its log line, with the trailing newline.
std::string format_evaluation_record(const EvaluationRecord& record);

}  // namespace smctune
