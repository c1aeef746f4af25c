#include "util/bounded_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace smctune {
namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes the descriptor on every path.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

FileReadError::FileReadError(Kind kind, const std::filesystem::path& path, std::string rule, std::string found)
    : std::runtime_error(path.string() + ": " + rule + ", got " + found),
      kind_(kind),
      rule_(std::move(rule)),
      found_(std::move(found)) {}

std::string read_regular_file(const std::filesystem::path& path, std::size_t max_bytes) {
  using Kind = FileReadError::Kind;
  // O_NONBLOCK: opening a FIFO without a writer returns at once (it is then refused as
  // not regular); it has no effect on the reads of a regular file.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) throw FileReadError(Kind::cannot_open, path, "a readable file", std::strerror(errno));
  struct stat st {};
  if (::fstat(file.fd, &st) != 0)
    throw FileReadError(Kind::read_failed, path, "a readable file", std::string("fstat: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw FileReadError(Kind::not_regular, path, "a regular file", kind_of(st.st_mode));
  const std::string limit = "at most " + std::to_string(max_bytes) + " bytes";
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    throw FileReadError(Kind::too_large, path, limit, std::to_string(st.st_size) + " bytes");
  std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  // Up to max_bytes + 1: a file that grew past the limit since fstat is refused too.
  for (;;) {
    if (done == bytes.size()) {
      if (bytes.size() > max_bytes) throw FileReadError(Kind::too_large, path, limit, "more (it grew while read)");
      bytes.resize(std::min(max_bytes + 1, std::max<std::size_t>(2 * bytes.size(), 4096)));
    }
    const ssize_t n = ::read(file.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FileReadError(Kind::read_failed, path, "a readable file", std::string("read error: ") + std::strerror(errno));
    }
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  bytes.resize(done);
  return bytes;
}

}  // namespace smctune
