// .ot node data through memory: one pass of memcpy per node instead of a stream call per field,
// with the same bytes and the same checks as the stream reader. The recursions carry each
// node's key (as OctoMap's iterators compute it) for the last-touch side table.
#include <sstream>

#include "octree_trav/TravOcTree.h"

namespace octotrav {

void TravOcTree::writeNodeRecurs(const TravOcTreeNode* node, NodeOut& out,
                                 const octomap::OcTreeKey& key, unsigned depth) const {
  uint32_t last_touch = 0;
  if (node->touchCount() > 0) {
    const auto it = last_touch_.find(touchKey(key, depth));
    if (it != last_touch_.end()) last_touch = it->second;
  }
  if (static_cast<std::size_t>(out.end - out.p) < kNodeFileBytes) out.room(out);
  out.p = node->writeTo(out.p, last_touch);
  unsigned char children = 0;
  for (unsigned i = 0; i < 8; ++i) {
    if (nodeChildExists(node, i)) children = static_cast<unsigned char>(children | (1u << i));
  }
  *out.p++ = static_cast<char>(children);
  if (!children) return;
  const octomap::key_type offset = static_cast<octomap::key_type>(tree_max_val >> (depth + 1));
  octomap::OcTreeKey child_key;
  for (unsigned i = 0; i < 8; ++i) {
    if (children & (1u << i)) {
      octomap::computeChildKey(i, offset, key, child_key);
      writeNodeRecurs(getNodeChild(node, i), out, child_key, depth + 1);
    }
  }
}

std::ostream& TravOcTree::writeData(std::ostream& s) const {
  if (!root) return s;
  std::string buf;
  buf.resize(size() * kNodeFileBytes);
  NodeOut out;
  out.p = buf.data();
  out.end = buf.data() + buf.size();
  out.room = [&buf](NodeOut& o) {
    const std::size_t used = static_cast<std::size_t>(o.p - buf.data());
    buf.resize(2 * buf.size() + kNodeFileBytes);
    o.p = buf.data() + used;
    o.end = buf.data() + buf.size();
  };
  writeNodeRecurs(root, out, rootKey(), 0);
  s.write(buf.data(), out.p - buf.data());
  return s;
}

std::string TravOcTree::header() const {
  std::ostringstream head;
  head << "# Octomap OcTree file\n# (feel free to add / change comments, but leave the first "
          "line as it is!)\n#\n";
  head << "id " << getTreeType() << "\n";
  head << "size " << size() << "\n";
  head << "res " << getResolution() << "\n";
  head << "data\n";
  return head.str();
}

std::string TravOcTree::serialize() const {
  std::string out = header();
  if (!root) return out;
  const std::size_t head = out.size();
  out.resize(head + size() * kNodeFileBytes);
  NodeOut o;
  o.p = out.data() + head;
  o.end = out.data() + out.size();
  o.room = [&out](NodeOut& n) {
    const std::size_t used = static_cast<std::size_t>(n.p - out.data());
    out.resize(2 * out.size() + kNodeFileBytes);
    n.p = out.data() + used;
    n.end = out.data() + out.size();
  };
  writeNodeRecurs(root, o, rootKey(), 0);
  out.resize(static_cast<std::size_t>(o.p - out.data()));
  return out;
}

bool TravOcTree::readNode(TravOcTreeNode* node, const char* p, const octomap::OcTreeKey& key,
                          unsigned depth, unsigned char& children) {
  uint32_t last_touch = 0;
  p = node->readFrom(p, last_touch);
  children = static_cast<unsigned char>(*p);
  ++nodes_read_;
  if (expected_nodes_ > 0 && nodes_read_ > expected_nodes_) {
    read_error_ = "more nodes than the header's size " + std::to_string(expected_nodes_);
    return false;
  }
  if (children != 0 && depth >= tree_depth) {
    read_error_ = "a node at the deepest level " + std::to_string(depth) + " has children";
    return false;
  }
  if (last_touch != 0) restoreLastTouch(node, key, depth, last_touch);
  return true;
}

bool TravOcTree::readNodeRecurs(TravOcTreeNode* node, const char*& p, const char* end,
                                const octomap::OcTreeKey& key, unsigned depth) {
  if (static_cast<std::size_t>(end - p) < kNodeFileBytes) {
    read_error_ = "data ends after " + std::to_string(nodes_read_) + " nodes (file truncated)";
    return false;
  }
  unsigned char children = 0;
  if (!readNode(node, p, key, depth, children)) return false;
  p += kNodeFileBytes;
  if (!children) return true;
  const octomap::key_type offset = static_cast<octomap::key_type>(tree_max_val >> (depth + 1));
  octomap::OcTreeKey child_key;
  for (unsigned i = 0; i < 8; ++i) {
    if (children & (1u << i)) {
      octomap::computeChildKey(i, offset, key, child_key);
      if (!readNodeRecurs(createNodeChild(node, i), p, end, child_key, depth + 1)) return false;
    }
  }
  return true;
}

bool TravOcTree::readDataFrom(const char* begin, const char* end, const char*& rest) {
  read_error_.clear();
  nodes_read_ = 0;
  rest = begin;
  if (root) {
    read_error_ = "reading into a tree that is not empty";
    return false;
  }
  last_touch_.clear();
  root = new TravOcTreeNode();
  tree_size = 0;
  size_changed = true;
  const char* p = begin;
  if (!readNodeRecurs(root, p, end, rootKey(), 0)) {
    clear();
    return false;
  }
  tree_size = calcNumNodes();
  rest = p;
  return true;
}

}  // namespace octotrav
