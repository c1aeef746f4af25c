#pragma once
// Results are written atomically: the content goes to a temporary file in the same
// directory (<name>.tmp<pid>), is flushed to the device (fsync), and is then renamed
// over the target, so a crash, a full disk or a refused run never leaves a half-written
// result: the target is either the old file, absent, or the new file whole. Parent
// directories are created.
//
// Failure: std::runtime_error whose message starts with the path concerned and gives
// the system's reason, e.g.
//   results/x/simulate.json: cannot write: No space left on device
//   results/x: cannot create the output directory: Not a directory
// and the temporary file is removed.
//
// A verb's whole result set is written through a ResultFolder (below), so that a
// failure part-way (a full disk, an I/O error, a refused report) leaves the previous
// folder, or none, never a mix.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace smctune {

void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// create_directories with the error above (no-op for an empty path or an existing
/// directory).
void create_output_directory(const std::filesystem::path& directory);

/// The result set of one run of a verb (docs/outputs.md "Result sets"), written as a
/// whole:
///
///   1. every file is written into a staging folder beside the target,
///      `<target>.tmp-<pid>` (same parent, so the same file system), never into the
///      target itself: a failure while writing (ENOSPC, EIO, a refusal) removes the
///      staging folder and leaves the target exactly as it was, or absent;
///   2. commit() puts the set in place. A target that does not exist is created by one
///      rename(2) of the staging folder: it appears whole or not at all. An existing
///      target (a folder with earlier results, the checkpoint log of `tune` and `pareto`,
///      or other files) keeps every entry the set does not hold; each entry the set holds
///      (a file, or a folder such as study/ or report/, replaced whole) is moved in, in
///      name order with the `last` names at the end (the verb's main result, e.g.
///      tuned.json after history.csv), the entry it replaces first moved to
///      `<target>.old-<pid>`. If a move fails, every move already made is undone (the
///      replaced entries go back) and the error is thrown: the target is the old one.
///      When every move succeeded, `<target>.old-<pid>` is removed.
///
/// Only a process killed during commit() (microseconds of renames) leaves a mix; the
/// replaced entries are then in `<target>.old-<pid>`. A process killed while writing
/// leaves `<target>.tmp-<pid>` beside an untouched target.
///
/// Failure: std::runtime_error naming the path (as write_file_atomic). The debug option
/// SMCTUNE_DEBUG_FAIL_COMMIT=N (environment; N >= 1) makes the N-th rename(2) of every
/// commit fail with EIO (a fresh target: 1 is its only rename; an existing one: each
/// replaced entry takes two, old out then new in), to test the undo (docs/fuzzing.md).
class ResultFolder {
 public:
  /// Creates the staging folder (and the target's parent). An existing target that is
  /// not a directory, or a parent that cannot be created: "<target>: cannot create the
  /// output directory: <reason>".
  explicit ResultFolder(const std::filesystem::path& target);
  /// Without commit(): removes the staging folder and everything in it. Never throws.
  ~ResultFolder();
  ResultFolder(const ResultFolder&) = delete;
  ResultFolder& operator=(const ResultFolder&) = delete;

  /// The folder the verb writes its files into.
  const std::filesystem::path& staging() const { return staging_; }
  /// Where the set goes.
  const std::filesystem::path& target() const { return target_; }

  /// Puts the staged set in place as the header says; `last`: entry names committed
  /// after all others, in this order. Throws std::runtime_error (the target unchanged).
  void commit(const std::vector<std::string>& last = {});

 private:
  std::filesystem::path target_;   // as given, without a trailing separator
  std::filesystem::path staging_;  // <target>.tmp-<pid>
  std::filesystem::path backup_;   // <target>.old-<pid>
  bool committed_ = false;
};

}  // namespace smctune
