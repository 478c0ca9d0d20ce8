#include "atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace sphfrac {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw std::runtime_error("cannot " + what + " " + path + ": " + std::strerror(errno));
}

void write_all(int fd, const void* data, std::size_t size, const std::string& path) {
  const char* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t written = ::write(fd, bytes, size);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) fail("write", path);
    bytes += written;
    size -= static_cast<std::size_t>(written);
  }
  // Complete on disk before it gets its name, so a crash cannot leave a named stub.
  if (::fsync(fd) != 0) fail("sync", path);
}

}  // namespace

void write_bytes_atomically(const std::string& path, const void* data, std::size_t size) {
  const fs::path target(path);
  const std::string folder = target.has_parent_path() ? target.parent_path().string() : ".";
  std::string staged = path + ".staged";
  int fd = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd >= 0) {
    write_all(fd, data, size, path);
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    ::unlink(staged.c_str());  // a leftover of a killed run would block the link
    const bool linked = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, staged.c_str(), AT_SYMLINK_FOLLOW) == 0;
    ::close(fd);
    if (!linked) fail("name", staged);
  } else {
    staged = path + ".partial";
    fd = ::open(staged.c_str(), O_CREAT | O_TRUNC | O_WRONLY | O_CLOEXEC, 0644);
    if (fd < 0) fail("create", staged);
    write_all(fd, data, size, staged);
    ::close(fd);
  }
  if (std::rename(staged.c_str(), path.c_str()) != 0) fail("rename", staged);
}

void rename_durably(const std::string& staged, const std::string& path) {
  const int fd = ::open(staged.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("open", staged);
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) fail("sync", staged);
  if (std::rename(staged.c_str(), path.c_str()) != 0) fail("rename", staged);
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_bytes_atomically(path, text.data(), text.size());
}

int remove_stale_staging_files(const std::string& folder) {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const auto extension = entry.path().extension();
    if (entry.is_regular_file(ec) && (extension == ".partial" || extension == ".staged"))
      removed += fs::remove(entry.path(), ec) ? 1 : 0;
  }
  return removed;
}

}  // namespace sphfrac
