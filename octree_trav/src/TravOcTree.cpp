#include "octree_trav/TravOcTree.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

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

bool TravOcTree::readNodeRecurs(TravOcTreeNode* node, std::istream& s, unsigned depth) {
  node->readData(s);
  char children_char = 0;
  s.read(&children_char, 1);
  if (!s) {
    read_error_ = "data ends after " + std::to_string(nodes_read_) + " nodes (file truncated)";
    return false;
  }
  ++nodes_read_;
  if (expected_nodes_ > 0 && nodes_read_ > expected_nodes_) {
    read_error_ = "more nodes than the header's size " + std::to_string(expected_nodes_);
    return false;
  }
  const auto children = static_cast<unsigned char>(children_char);
  if (children != 0 && depth >= tree_depth) {
    read_error_ = "a node at the deepest level " + std::to_string(depth) + " has children";
    return false;
  }
  for (unsigned i = 0; i < 8; ++i) {
    if (children & (1u << i)) {
      if (!readNodeRecurs(createNodeChild(node, i), s, depth + 1)) return false;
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
  const bool ok = readNodeRecurs(root, s, 0);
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

Result<std::unique_ptr<TravOcTree>> TravOcTree::readStream(std::istream& s,
                                                           const std::string& name) {
  std::string id;
  std::size_t size = 0;
  double res = 0.0;
  Status st = parseHeader(s, name, id, size, res);
  if (!st) return st;
  if (id != kTreeType) {
    return Status::badFile("TravOcTree::read: '" + name + "' has tree type '" + id +
                           "', expected 'TravOcTree' (convert it with 'octotrav build' or use "
                           "the matching OctoMap tool)");
  }
  auto tree = std::make_unique<TravOcTree>(res);
  // The node data at once, parsed in memory (a stream call per field costs more than the disk).
  const std::vector<char> data = readRest(s);
  const char* begin = data.data();
  const char* end = begin + data.size();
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

Result<std::unique_ptr<TravOcTree>> TravOcTree::readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    return Status::notFound("TravOcTree::read: cannot open '" + path +
                            "': " + std::strerror(errno));
  }
  return readStream(f, path);
}

Status TravOcTree::writeFileAtomic(const std::string& path) const {
  const std::string data = serialize();
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    return Status::io("TravOcTree::write: cannot create '" + tmp + "': " + std::strerror(errno));
  }
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string err = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      return Status::io("TravOcTree::write: writing '" + tmp + "' failed: " + err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    return Status::io("TravOcTree::write: flushing '" + tmp + "' failed: " + err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    return Status::io("TravOcTree::write: renaming onto '" + path + "' failed: " + err);
  }
  // Make the rename itself durable.
  std::string dir =
      path.substr(0, path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/'));
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return Status::ok();
}

}  // namespace octotrav
