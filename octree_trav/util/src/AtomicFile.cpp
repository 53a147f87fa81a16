#include "octree_trav/util/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace octotrav::util {

namespace {

std::string errnoText() { return std::strerror(errno); }

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// A temporary name beside path that no other writer uses: the process id and a count, created
// with O_EXCL (mkstemp would do, but gives every file mode 0600).
int createTemporary(const std::string& path, std::string& temp) {
  static std::atomic<unsigned> next{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    temp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(next++);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

// fsync, so that the rename never publishes a file whose data is still in flight. The writer
// closed its own descriptor; the data of the file is flushed through any other.
bool syncFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}

// fsync of the directory makes the rename itself durable. Best effort: the new file is in
// place and complete either way, and some file systems refuse to sync a directory.
void syncDirectory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

Status writeFileAtomically(const std::string& path, const std::string& what,
                           const std::function<Status(const std::string& temp_path)>& writer) {
  if (path.empty()) return Status::invalid("write " + what + ": empty output path");
  std::string temp;
  const int fd = createTemporary(path, temp);
  if (fd < 0) {
    return Status::io("write " + what + ": cannot create a temporary file beside '" + path +
                      "': " + errnoText());
  }
  ::close(fd);
  Status st = writer(temp);
  if (st.isOk() && !syncFile(temp)) {
    st = Status::io("write " + what + ": cannot flush '" + temp + "': " + errnoText());
  }
  if (st.isOk() && std::rename(temp.c_str(), path.c_str()) != 0) {
    st = Status::io("write " + what + ": cannot rename '" + temp + "' to '" + path +
                    "': " + errnoText());
  }
  if (!st.isOk()) {
    std::remove(temp.c_str());
    return st;
  }
  syncDirectory(directoryOf(path));
  return st;
}

Status writeFileAtomically(const std::string& path, const std::string& what,
                           std::string_view bytes) {
  return writeFileAtomically(path, what, [&](const std::string& temp) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) return Status::io("write " + what + ": cannot open '" + temp + "': " + errnoText());
    if (!writeAll(fd, bytes.data(), bytes.size())) {
      const std::string err = errnoText();
      ::close(fd);
      return Status::io("write " + what + ": writing '" + temp + "' failed: " + err);
    }
    if (::close(fd) != 0) {
      return Status::io("write " + what + ": closing '" + temp + "' failed: " + errnoText());
    }
    return Status::ok();
  });
}

bool writeAll(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

}  // namespace octotrav::util
