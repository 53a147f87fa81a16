#include "octree_trav/TravOcTree.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <streambuf>
#include <vector>

#include "octree_trav/util/AtomicFile.h"

namespace octotrav {

TravOcTree::StaticMemberInitializer TravOcTree::trav_oc_tree_member_init_;

TravOcTree::StaticMemberInitializer::StaticMemberInitializer() {
  auto* tree = new TravOcTree(0.1);
  tree->clearKeyRays();
  octomap::AbstractOcTree::registerTreeType(tree);
}

TravOcTree::TravOcTree(double res) : octomap::OccupancyOcTreeBase<TravOcTreeNode>(res) {
  if (!(res > 0.0) || !std::isfinite(res)) {
    throw std::invalid_argument("TravOcTree: resolution " + std::to_string(res) +
                                " is not a positive finite number");
  }
  trav_oc_tree_member_init_.ensureLinking();
}

bool TravOcTree::isNodeCollapsible(const TravOcTreeNode* node) const {
  if (!nodeChildExists(node, 0)) return false;
  const TravOcTreeNode* first = getNodeChild(node, 0);
  if (nodeHasChildren(first) || first->hasPayload()) return false;
  for (unsigned i = 1; i < 8; ++i) {
    if (!nodeChildExists(node, i)) return false;
    const TravOcTreeNode* c = getNodeChild(node, i);
    if (nodeHasChildren(c) || c->hasPayload() || c->getValue() != first->getValue()) return false;
  }
  return true;
}

TravOcTreeNode* TravOcTree::searchWithDepth(const octomap::OcTreeKey& key, unsigned& depth) const {
  TravOcTreeNode* node = root;
  depth = 0;
  if (!node) return nullptr;
  while (depth < tree_depth && nodeHasChildren(node)) {
    const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(tree_depth - 1 - depth));
    if (!nodeChildExists(node, pos)) return nullptr;
    node = getNodeChild(node, pos);
    ++depth;
  }
  return node;
}

TravOcTreeNode* TravOcTree::touch(const octomap::OcTreeKey& key, double stamp_s) {
  unsigned depth = 0;
  TravOcTreeNode* node = searchWithDepth(key, depth);
  if (!node) return nullptr;
  const uint32_t s = static_cast<uint32_t>(std::clamp(stamp_s, 0.0, 4294967295.0));
  octomap::OcTreeKey k;
  for (unsigned i = 0; i < 3; ++i) k[i] = adjustKeyAtDepth(key[i], depth);
  uint32_t& last = last_touch_[touchKey(k, depth)];
  // A node never touched may find an entry left by a node deleted before it: start afresh.
  last = node->touchCount() == 0 ? s : std::max(last, s);
  node->addTouch();
  return node;
}

uint32_t TravOcTree::lastTouchSeconds(const octomap::OcTreeKey& key) const {
  unsigned depth = 0;
  const TravOcTreeNode* node = searchWithDepth(key, depth);
  if (!node || node->touchCount() == 0) return 0;
  octomap::OcTreeKey k;
  for (unsigned i = 0; i < 3; ++i) k[i] = adjustKeyAtDepth(key[i], depth);
  const auto it = last_touch_.find(touchKey(k, depth));
  return it == last_touch_.end() ? 0 : it->second;
}

void TravOcTree::restoreLastTouch(const TravOcTreeNode* node, const octomap::OcTreeKey& key,
                                  unsigned depth, uint32_t last_touch_s) {
  if (node->touchCount() > 0) last_touch_[touchKey(key, depth)] = last_touch_s;
}

std::size_t TravOcTree::sideTableMemoryUsage() const {
  // An entry is one allocation: the next pointer and the pair, plus malloc's 8-byte header,
  // rounded up to malloc's 16-byte granule.
  constexpr std::size_t entry =
      (sizeof(void*) + sizeof(std::pair<const uint64_t, uint32_t>) + 8 + 15) / 16 * 16;
  return last_touch_.bucket_count() * sizeof(void*) + last_touch_.size() * entry;
}

std::size_t TravOcTree::memoryUsage() const {
  return octomap::OccupancyOcTreeBase<TravOcTreeNode>::memoryUsage() + sideTableMemoryUsage();
}

void TravOcTree::clear() {
  octomap::OccupancyOcTreeBase<TravOcTreeNode>::clear();
  last_touch_.clear();
}

bool TravOcTree::readNodeRecurs(TravOcTreeNode* node, std::istream& s,
                                const octomap::OcTreeKey& key, unsigned depth) {
  char buf[kNodeFileBytes];
  unsigned char children = 0;
  if (!s.read(buf, sizeof(buf))) {
    read_error_ = "data ends after " + std::to_string(nodes_read_) + " nodes (file truncated)";
    return false;
  }
  if (!readNode(node, buf, key, depth, children)) return false;
  const octomap::key_type offset = static_cast<octomap::key_type>(tree_max_val >> (depth + 1));
  octomap::OcTreeKey child_key;
  for (unsigned i = 0; i < 8; ++i) {
    if (children & (1u << i)) {
      octomap::computeChildKey(i, offset, key, child_key);
      if (!readNodeRecurs(createNodeChild(node, i), s, child_key, depth + 1)) return false;
    }
  }
  return true;
}

std::istream& TravOcTree::readData(std::istream& s) {
  read_error_.clear();
  nodes_read_ = 0;
  if (root) {
    read_error_ = "reading into a tree that is not empty";
    s.setstate(std::ios::failbit);
    return s;
  }
  root = new TravOcTreeNode();
  tree_size = 0;
  size_changed = true;
  last_touch_.clear();
  const bool ok = readNodeRecurs(root, s, rootKey(), 0);
  if (!ok) {
    clear();
    s.setstate(std::ios::failbit);
    return s;
  }
  tree_size = calcNumNodes();
  return s;
}

namespace {

// Reads "# Octomap OcTree file" then `key value` lines up to "data" (OctoMap's header).
Status parseHeader(std::istream& s, const std::string& name, std::string& id, std::size_t& size,
                   double& res) {
  std::string line;
  if (!std::getline(s, line) || line.rfind("# Octomap OcTree file", 0) != 0) {
    return Status::badFile("TravOcTree::read: '" + name +
                           "' is not an OctoMap .ot file (first line is not "
                           "'# Octomap OcTree file')");
  }
  bool have_id = false, have_size = false, have_res = false;
  for (int lines = 0; lines < 64; ++lines) {
    if (!std::getline(s, line)) break;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "data") {
      if (!have_id || !have_size || !have_res) {
        return Status::badFile("TravOcTree::read: '" + name +
                               "' header lacks one of 'id', 'size', 'res' before 'data'");
      }
      return Status::ok();
    }
    if (key == "id") {
      have_id = static_cast<bool>(ls >> id);
    } else if (key == "size") {
      long long v = -1;
      if (!(ls >> v) || v < 0) {
        return Status::badFile("TravOcTree::read: '" + name + "' has a bad size line '" + line +
                               "'");
      }
      size = static_cast<std::size_t>(v);
      have_size = true;
    } else if (key == "res") {
      std::string tok;
      ls >> tok;
      char* end = nullptr;
      res = std::strtod(tok.c_str(), &end);
      if (tok.empty() || *end != '\0' || !std::isfinite(res) || !(res > 0.0)) {
        return Status::badFile("TravOcTree::read: '" + name + "' has resolution '" + tok +
                               "', which is not a positive finite number");
      }
      have_res = true;
    } else {
      return Status::badFile("TravOcTree::read: '" + name + "' has an unknown header line '" +
                             line + "'");
    }
  }
  return Status::badFile("TravOcTree::read: '" + name + "' has no 'data' line in its header");
}

// The rest of the stream. A seekable stream (a file) is read in one call into a buffer of its
// exact size: growing a buffer chunk by chunk copied the data over and over and faulted in fresh
// pages each time, which cost more than parsing it.
std::vector<char> readRest(std::istream& s) {
  std::vector<char> data;
  const std::streampos pos = s.tellg();
  if (pos != std::streampos(-1) && s.seekg(0, std::ios::end)) {
    const std::streampos end = s.tellg();
    s.seekg(pos);
    if (end != std::streampos(-1) && end >= pos && s) {
      data.resize(static_cast<std::size_t>(end - pos));
      s.read(data.data(), static_cast<std::streamsize>(data.size()));
      data.resize(static_cast<std::size_t>(s.gcount()));
      return data;
    }
  }
  s.clear();
  char chunk[1 << 16];
  while (s.read(chunk, sizeof(chunk)) || s.gcount() > 0) {
    data.insert(data.end(), chunk, chunk + s.gcount());
  }
  return data;
}

}  // namespace

namespace {

// A read-only stream over bytes in memory (the header of a mapped file), telling how far it got.
class MemoryStreamBuf : public std::streambuf {
 public:
  MemoryStreamBuf(const char* begin, const char* end) {
    char* b = const_cast<char*>(begin);  // only ever read
    setg(b, b, const_cast<char*>(end));
  }
  const char* position() const { return gptr(); }
};

// A whole file mapped read-only (pages populated at once: fewer faults than touching them one by
// one, and no copy into a buffer); empty when the file cannot be mapped.
class MappedFile {
 public:
  explicit MappedFile(int fd) {
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size <= 0) return;
    void* p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ,
                     MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p == MAP_FAILED) return;
    data_ = static_cast<const char*>(p);
    size_ = static_cast<std::size_t>(st.st_size);
  }
  ~MappedFile() {
    if (data_) ::munmap(const_cast<char*>(data_), size_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  const char* begin() const { return data_; }
  const char* end() const { return data_ + size_; }
  bool mapped() const { return data_ != nullptr; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace

Result<std::unique_ptr<TravOcTree>> TravOcTree::readBody(const std::string& name,
                                                         const std::string& id, std::size_t size,
                                                         double res, const char* begin,
                                                         const char* end) {
  if (id != kTreeType) {
    return Status::badFile("TravOcTree::read: '" + name + "' has tree type '" + id +
                           "', expected 'TravOcTree' (convert it with 'octotrav build' or use "
                           "the matching OctoMap tool)");
  }
  auto tree = std::make_unique<TravOcTree>(res);
  const char* rest = begin;
  if (size > 0) {
    tree->setExpectedNodes(size);
    tree->readDataFrom(begin, end, rest);
    if (!tree->lastReadError().empty()) {
      return Status::badFile("TravOcTree::read: '" + name + "': " + tree->lastReadError() +
                             "; the header says " + std::to_string(size) + " nodes");
    }
    if (tree->size() != size) {
      return Status::badFile("TravOcTree::read: '" + name + "' holds " +
                             std::to_string(tree->size()) + " nodes but its header says " +
                             std::to_string(size) + " (file truncated or corrupted)");
    }
  }
  if (rest != end) {
    return Status::badFile("TravOcTree::read: '" + name + "' has trailing bytes after its " +
                           std::to_string(size) + " nodes (file corrupted)");
  }
  return tree;
}

Result<std::unique_ptr<TravOcTree>> TravOcTree::readStream(std::istream& s,
                                                           const std::string& name) {
  std::string id;
  std::size_t size = 0;
  double res = 0.0;
  Status st = parseHeader(s, name, id, size, res);
  if (!st) return st;
  // The node data at once, parsed in memory (a stream call per field costs more than the disk).
  const std::vector<char> data = readRest(s);
  return readBody(name, id, size, res, data.data(), data.data() + data.size());
}

Result<std::unique_ptr<TravOcTree>> TravOcTree::readFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    return Status::notFound("TravOcTree::read: cannot open '" + path +
                            "': " + std::strerror(errno));
  }
  const MappedFile file(fd);
  ::close(fd);  // the mapping stays valid
  if (!file.mapped()) {
    // Not a regular file, or empty: through a stream, which says what is wrong.
    std::ifstream f(path, std::ios::binary);
    if (!f) {
      return Status::notFound("TravOcTree::read: cannot open '" + path +
                              "': " + std::strerror(errno));
    }
    return readStream(f, path);
  }
  MemoryStreamBuf buf(file.begin(), file.end());
  std::istream s(&buf);
  std::string id;
  std::size_t size = 0;
  double res = 0.0;
  Status st = parseHeader(s, path, id, size, res);
  if (!st) return st;
  return readBody(path, id, size, res, buf.position(), file.end());
}

Status TravOcTree::writeFileAtomic(const std::string& path) const {
  return util::writeFileAtomically(path, "map", [this](const std::string& temp) -> Status {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) {
      return Status::io("TravOcTree::write: cannot open '" + temp + "': " + std::strerror(errno));
    }
    // The nodes go out through a small buffer as they are serialised: no copy of the whole map
    // in memory (whose fresh pages cost more than the serialisation).
    std::vector<char> buf(kWriteChunkBytes);
    const std::string head = header();
    int write_errno = 0;
    bool ok = util::writeAll(fd, head.data(), head.size());
    if (!ok) write_errno = errno;
    if (ok && root) {
      NodeOut out;
      out.p = buf.data();
      out.end = buf.data() + buf.size();
      out.room = [&](NodeOut& o) {
        if (ok && !util::writeAll(fd, buf.data(), static_cast<std::size_t>(o.p - buf.data()))) {
          ok = false;
          write_errno = errno;
        }
        o.p = buf.data();  // after a failure the rest is dropped; the file is removed
      };
      writeNodeRecurs(root, out, rootKey(), 0);
      out.room(out);
    }
    if (!ok) {
      ::close(fd);
      return Status::io("TravOcTree::write: writing '" + temp +
                        "' failed: " + std::strerror(write_errno));
    }
    if (::close(fd) != 0) {
      return Status::io("TravOcTree::write: closing '" + temp +
                        "' failed: " + std::strerror(errno));
    }
    return Status::ok();
  });
}

}  // namespace octotrav
