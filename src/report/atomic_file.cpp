#include "report/atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace smctune {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int error) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(error));
}

// Writes everything to fd; errno of the failure, 0 on success.
int write_everything(int fd, std::string_view content) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

// The path of the folder `target` names, without a trailing separator; ".", ".." and
// paths ending in them made absolute, a bare name ("run") taken in the working
// directory ("./run"), so that a sibling "<name>.tmp-<pid>" exists.
std::filesystem::path folder_path(const std::filesystem::path& target) {
  std::filesystem::path p = target;
  while (!p.empty() && !p.has_filename() && p != p.root_path()) p = p.parent_path();  // "dir/" -> "dir"
  if (p.empty() || p.filename() == "." || p.filename() == ".." || !p.has_filename()) {
    p = std::filesystem::absolute(p.empty() ? std::filesystem::path(".") : p).lexically_normal();
    if (!p.has_filename()) p = p.parent_path();
  }
  if (p.is_relative() && !p.has_parent_path()) p = std::filesystem::path(".") / p;  // "run": ./run
  if (!p.has_filename() || !p.has_parent_path())
    throw std::runtime_error(target.string() + ": cannot create the output directory: a result folder needs a parent "
                             "folder (not the root directory)");
  return p;
}

// SMCTUNE_DEBUG_FAIL_COMMIT=N: the N-th move of a commit fails (EIO); `moves` counts
// the moves of the commit so far.
bool debug_commit_failure(long& moves) {
  const char* value = std::getenv("SMCTUNE_DEBUG_FAIL_COMMIT");
  if (value == nullptr || *value == '\0') return false;
  long n = 0;
  const char* end = value + std::strlen(value);
  const auto [stop, error] = std::from_chars(value, end, n);
  if (error != std::errc() || stop != end || n < 1)
    throw std::runtime_error(std::string("SMCTUNE_DEBUG_FAIL_COMMIT: rule an integer N >= 1, got '") + value + "'");
  return ++moves == n;
}

int move_entry(const std::filesystem::path& from, const std::filesystem::path& to, long& moves) {
  if (debug_commit_failure(moves)) return EIO;
  return ::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

bool entry_exists(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::exists(std::filesystem::symlink_status(path, ec));
}

}  // namespace

void create_output_directory(const std::filesystem::path& directory) {
  if (directory.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw std::runtime_error(directory.string() + ": cannot create the output directory: " + ec.message());
  if (!std::filesystem::is_directory(directory, ec))
    throw std::runtime_error(directory.string() + ": cannot create the output directory: " + std::strerror(ENOTDIR));
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  if (path.has_parent_path()) create_output_directory(path.parent_path());
  const std::filesystem::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot write", errno);
  int error = write_everything(fd, content);
  if (error == 0 && ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) error = errno;  // EINVAL: no sync (pipe, /dev)
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && ::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(tmp.c_str());
    fail(path, "cannot write", error);
  }
}

ResultFolder::ResultFolder(const std::filesystem::path& target) : target_(folder_path(target)) {
  const std::string pid = std::to_string(::getpid());
  staging_ = target_.string() + ".tmp-" + pid;
  backup_ = target_.string() + ".old-" + pid;
  const auto cannot = [&](const std::string& reason) {
    throw std::runtime_error(target_.string() + ": cannot create the output directory: " + reason);
  };
  std::error_code ec;
  const auto status = std::filesystem::status(target_, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status)) cannot(std::strerror(ENOTDIR));
  std::filesystem::create_directories(target_.parent_path(), ec);
  if (ec) cannot(ec.message());
  if (!std::filesystem::is_directory(target_.parent_path(), ec)) cannot(std::strerror(ENOTDIR));
  std::filesystem::remove_all(staging_, ec);  // left by a killed process that had this pid
  if (::mkdir(staging_.c_str(), 0755) != 0) cannot(std::strerror(errno));
}

ResultFolder::~ResultFolder() {
  std::error_code ec;
  if (!committed_) std::filesystem::remove_all(staging_, ec);
}

void ResultFolder::commit(const std::vector<std::string>& last) {
  const auto fail = [&](const std::string& what, int error) {
    throw std::runtime_error(target_.string() + ": " + what + ": " + std::strerror(error) + " (" + target_.string() +
                             " is left as it was)");
  };
  std::error_code ec;
  long moves = 0;
  if (!entry_exists(target_)) {
    if (const int error = move_entry(staging_, target_, moves)) fail("cannot commit the result folder " + staging_.string(), error);
    committed_ = true;
    return;
  }
  // Name order, the `last` names at the end in their order.
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(staging_)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  for (const auto& name : last) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) continue;
    names.erase(it);
    names.push_back(name);
  }
  struct Move {
    std::string name;
    bool replaced;
  };
  std::vector<Move> done;
  bool backup_made = false;
  // Puts everything back: the new entries to staging, the replaced ones to the target.
  const auto undo = [&] {
    bool clean = true;
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      clean = ::rename((target_ / it->name).c_str(), (staging_ / it->name).c_str()) == 0 && clean;
      if (it->replaced) clean = ::rename((backup_ / it->name).c_str(), (target_ / it->name).c_str()) == 0 && clean;
    }
    if (backup_made) clean = ::rmdir(backup_.c_str()) == 0 && clean;
    return clean;
  };
  for (const std::string& name : names) {
    const bool replaced = entry_exists(target_ / name);
    int error = 0;
    if (replaced && !backup_made) {
      if (::mkdir(backup_.c_str(), 0755) != 0) error = errno;
      else backup_made = true;
    }
    if (error == 0 && replaced) error = move_entry(target_ / name, backup_ / name, moves);
    if (error == 0) {
      error = move_entry(staging_ / name, target_ / name, moves);
      if (error != 0 && replaced) ::rename((backup_ / name).c_str(), (target_ / name).c_str());
    }
    if (error != 0) {
      const bool clean = undo();
      if (!clean)
        throw std::runtime_error(target_.string() + "/" + name + ": cannot commit the result set: " + std::strerror(error) +
                                 "; undoing it failed too: the replaced entries are in " + backup_.string());
      fail("cannot commit the result set (at " + name + ")", error);
    }
    done.push_back({name, replaced});
  }
  committed_ = true;
  std::filesystem::remove_all(backup_, ec);
  std::filesystem::remove(staging_, ec);  // empty now
}

}  // namespace smctune
