#include "octree_trav/image/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace octotrav::image {

namespace {

std::string errnoText() { return std::strerror(errno); }

// fsync so that the rename below never publishes a file whose data is still in flight.
bool syncFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

Status writeFileAtomically(const std::string& path, const std::string& what,
                           const std::function<Status(const std::string& temp_path)>& writer) {
  if (path.empty()) return Status::invalid("write " + what + ": empty output path");
  std::string pattern = path + ".tmp-XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) {
    return Status::io("write " + what + ": cannot create a temporary file beside '" + path +
                      "': " + errnoText());
  }
  ::close(fd);
  const std::string temp(buf.data());
  Status st = writer(temp);
  if (st.isOk() && !syncFile(temp)) {
    st = Status::io("write " + what + ": cannot flush '" + temp + "': " + errnoText());
  }
  if (st.isOk() && std::rename(temp.c_str(), path.c_str()) != 0) {
    st = Status::io("write " + what + ": cannot rename '" + temp + "' to '" + path +
                    "': " + errnoText());
  }
  if (!st.isOk()) std::remove(temp.c_str());
  return st;
}

}  // namespace octotrav::image
