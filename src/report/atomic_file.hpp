#pragma once
// Results are written atomically: the content goes to a temporary file in the same
// directory, which is then renamed over the target, so a crash or a refused run never
// leaves a half-written result. Parent directories are created. Throws
// std::runtime_error naming the path on failure.
#include <filesystem>
#include <string_view>

namespace smctune {

void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace smctune
