#pragma once
// Shared pieces of the libFuzzer targets (fuzz/*_fuzzer.cpp): a private scratch
// directory per fuzzing process (on /dev/shm when it exists, so inputs written as files
// never touch the disk; removed at exit) and whole-file helpers.
//
// Every target follows one contract: the refusal the product documents for bad input
// (StudyError: file:line:column or the --set, key, rule, value) is the expected answer
// and is swallowed; anything else that escapes -- another exception type, a crash, an
// AddressSanitizer or UndefinedBehaviorSanitizer report, a leak, a hang -- is a finding.
#include <filesystem>
#include <string>
#include <string_view>

namespace smctune::fuzz {

/// The process's scratch directory (created on first use).
const std::filesystem::path& scratch_directory();

/// Replaces the content of `path` with `content`. Aborts (a harness failure, not a
/// finding) when the file cannot be written.
void write_whole_file(const std::filesystem::path& path, std::string_view content);

/// A file of the source tree (e.g. "studies/paper-pendulum.toml"), read whole.
std::string source_file(const std::string& relative_path);

}  // namespace smctune::fuzz
