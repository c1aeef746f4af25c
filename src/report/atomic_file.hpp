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
#include <filesystem>
#include <string_view>

namespace smctune {

void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// create_directories with the error above (no-op for an empty path or an existing
/// directory).
void create_output_directory(const std::filesystem::path& directory);

}  // namespace smctune
