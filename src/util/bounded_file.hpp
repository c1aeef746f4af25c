#pragma once
// Reading an input file whole, with a size limit (docs/study-inheritance.md "Bounded
// input"): study files, the bases they extend, evaluation logs and the files of a run
// folder are read by read_regular_file(), never by a plain stream, so that
//
//   - only a regular file is read (a symbolic link is followed): a directory, a device
//     (/dev/zero, /dev/full), a FIFO or a socket is refused before a byte is read; the
//     file is opened with O_NONBLOCK, so a FIFO without a writer is refused, not waited
//     on;
//   - a file larger than `max_bytes` is refused (its size is checked on the open
//     descriptor, then at most max_bytes + 1 bytes are read, so a file that grows while
//     it is read is refused too): nothing unbounded is held in memory;
//   - every read error (EIO, ...) is an error, never a short or empty file.
//
// Failure: FileReadError, whose what() is "<path>: <rule>, got <found>", e.g.
//   studies/x: a regular file, got a directory
//   studies/big.toml: at most 1048576 bytes, got 2000000 bytes
//   studies/b.toml: a readable file, got read error: Input/output error
//   studies/none.toml: a readable file, got No such file or directory
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace smctune {

class FileReadError : public std::runtime_error {
 public:
  enum class Kind { cannot_open, not_regular, too_large, read_failed };
  FileReadError(Kind kind, const std::filesystem::path& path, std::string rule, std::string found);
  Kind kind() const { return kind_; }
  /// What the file must be ("a regular file", "at most N bytes", "a readable file").
  const std::string& rule() const { return rule_; }
  /// What it was ("a directory", "2000000 bytes", "No such file or directory", ...).
  const std::string& found() const { return found_; }

 private:
  Kind kind_;
  std::string rule_;
  std::string found_;
};

/// The bytes of the regular file `path`, at most `max_bytes` of them. Throws
/// FileReadError as the header says.
std::string read_regular_file(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace smctune
