// .ot node data through memory: one pass of memcpy per node instead of a stream call per field,
// with the same bytes and the same checks as the stream reader.
#include <sstream>

#include "octree_trav/TravOcTree.h"

namespace octotrav {

namespace {
constexpr std::size_t kNodeBytes = TravOcTreeNode::kSerializedBytes + 1;  // + child bits
}

void TravOcTree::writeNodeRecurs(const TravOcTreeNode* node, char*& p) const {
  p = node->writeTo(p);
  unsigned char children = 0;
  for (unsigned i = 0; i < 8; ++i) {
    if (nodeChildExists(node, i)) children = static_cast<unsigned char>(children | (1u << i));
  }
  *p++ = static_cast<char>(children);
  for (unsigned i = 0; i < 8; ++i) {
    if (children & (1u << i)) writeNodeRecurs(getNodeChild(node, i), p);
  }
}

std::ostream& TravOcTree::writeData(std::ostream& s) const {
  if (!root) return s;
  std::string buf(size() * kNodeBytes, '\0');
  char* p = buf.data();
  writeNodeRecurs(root, p);
  s.write(buf.data(), p - buf.data());
  return s;
}

std::string TravOcTree::serialize() const {
  // OctoMap's header, as AbstractOcTree::write prints it.
  std::ostringstream head;
  head << "# Octomap OcTree file\n# (feel free to add / change comments, but leave the first "
          "line as it is!)\n#\n";
  head << "id " << getTreeType() << "\n";
  head << "size " << size() << "\n";
  head << "res " << getResolution() << "\n";
  head << "data\n";
  std::string out = head.str();
  const std::size_t header = out.size();
  out.resize(header + size() * kNodeBytes);
  char* p = out.data() + header;
  if (root) writeNodeRecurs(root, p);
  out.resize(static_cast<std::size_t>(p - out.data()));
  return out;
}

bool TravOcTree::readNodeRecurs(TravOcTreeNode* node, const char*& p, const char* end,
                                unsigned depth) {
  if (static_cast<std::size_t>(end - p) < kNodeBytes) {
    read_error_ = "data ends after " + std::to_string(nodes_read_) + " nodes (file truncated)";
    return false;
  }
  p = node->readFrom(p);
  const auto children = static_cast<unsigned char>(*p++);
  ++nodes_read_;
  if (expected_nodes_ > 0 && nodes_read_ > expected_nodes_) {
    read_error_ = "more nodes than the header's size " + std::to_string(expected_nodes_);
    return false;
  }
  if (children != 0 && depth >= tree_depth) {
    read_error_ = "a node at the deepest level " + std::to_string(depth) + " has children";
    return false;
  }
  for (unsigned i = 0; i < 8; ++i) {
    if (children & (1u << i)) {
      if (!readNodeRecurs(createNodeChild(node, i), p, end, depth + 1)) return false;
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
  root = new TravOcTreeNode();
  tree_size = 0;
  size_changed = true;
  const char* p = begin;
  if (!readNodeRecurs(root, p, end, 0)) {
    clear();
    return false;
  }
  tree_size = calcNumNodes();
  rest = p;
  return true;
}

}  // namespace octotrav
