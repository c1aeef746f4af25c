#include "fuzz_support.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace smctune::fuzz {
namespace {

std::filesystem::path make_scratch_directory() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path root = fs::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0 ? fs::path("/dev/shm")
                                                                                             : fs::temp_directory_path();
  std::string pattern = (root / "smctune-fuzz-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) {
    std::perror("smctune fuzz: mkdtemp");
    std::abort();
  }
  return pattern;
}

}  // namespace

const std::filesystem::path& scratch_directory() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = make_scratch_directory();
    static std::filesystem::path to_remove = d;
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(to_remove, ignored);
    });
    return d;
  }();
  return dir;
}

void write_whole_file(const std::filesystem::path& path, std::string_view content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.flush();
  if (!out) {
    std::fprintf(stderr, "smctune fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

std::string source_file(const std::string& relative_path) {
  const std::string path = std::string(SMCTUNE_SOURCE_DIR) + "/" + relative_path;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "smctune fuzz: cannot read %s\n", path.c_str());
    std::abort();
  }
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace smctune::fuzz
