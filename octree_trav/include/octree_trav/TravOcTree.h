#pragma once

#include <octomap/OccupancyOcTreeBase.h>

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "octree_trav/KeyUpdate.h"
#include "octree_trav/Status.h"
#include "octree_trav/TravOcTreeNode.h"

namespace octotrav {

/// The traversability octree: OctoMap's occupancy octree over TravOcTreeNode, registered with
/// octomap::AbstractOcTree under the tree type name "TravOcTree" so that
/// AbstractOcTree::read("map.ot") returns one in any program that links this library.
///
/// Pruning rule: eight children merge only when all are leaves with equal log-odds and none
/// carries traversability payload (endpoints, a score, flags, touches). Free and unknown space
/// prunes as in OctoMap; surface data never does.
class TravOcTree : public octomap::OccupancyOcTreeBase<TravOcTreeNode> {
 public:
  static constexpr const char* kTreeType = "TravOcTree";
  /// Bytes of one node in a .ot file: its payload and OctoMap's child byte.
  static constexpr std::size_t kNodeFileBytes = TravOcTreeNode::kSerializedBytes + 1;
  /// writeFileAtomic serialises into a buffer of this size and writes it out when full.
  static constexpr std::size_t kWriteChunkBytes = std::size_t{1} << 20;

  /// @param resolution leaf edge [m], positive and finite (throws std::invalid_argument if not)
  explicit TravOcTree(double resolution);

  /// OctoMap's copy constructor would copy children as plain OcTreeNodes (slicing our node):
  /// copy through writeData/readData instead.
  TravOcTree(const TravOcTree&) = delete;
  TravOcTree& operator=(const TravOcTree&) = delete;

  TravOcTree* create() const override { return new TravOcTree(resolution); }
  std::string getTreeType() const override { return kTreeType; }

  bool isNodeCollapsible(const TravOcTreeNode* node) const override;

  /// Applies a scan's leaf updates in one descent: `updates` sorted by Morton code, each key
  /// once; a hit adds prob_hit and its endpoint heights (`heights`; those above `sensor_z`, the
  /// scan's sensor height, were seen from below), a miss prob_miss. The
  /// leaves end as OctoMap's updateNode would leave them one key at a time (same clamping,
  /// same pruning), but each inner node on the way is visited, pruned and refreshed once.
  /// Appends to `changed` the hits and the misses that turned an occupied voxel free, in batch
  /// order. With threads > 1, the batch is cut into subtrees of similar size that the threads
  /// take as each gets free, the nodes above them finished after (same result).
  /// With `changed_leaves`, also appends, for each key appended to `changed`, a copy of its
  /// leaf as the batch left it (the node's value, no children): the caller reads the changed
  /// leaves without a search, each taken while the batch had it in cache.
  /// With `clamped_misses`, also appends the Morton code of each leaf a miss left at the
  /// clamping minimum (a ClampedFreeMask's bits), in no particular order.
  /// With `created_free`, also appends the Morton code of each leaf a miss created (space first
  /// seen, free), in no particular order.
  void applyKeyUpdates(const std::vector<KeyUpdate>& updates, const std::vector<float>& heights,
                       float sensor_z, std::vector<octomap::OcTreeKey>& changed,
                       unsigned threads = 1, std::vector<TravOcTreeNode>* changed_leaves = nullptr,
                       std::vector<uint64_t>* clamped_misses = nullptr,
                       std::vector<uint64_t>* created_free = nullptr);
  /// The same for the updates [begin, end).
  void applyKeyUpdates(const KeyUpdate* begin, const KeyUpdate* end,
                       const std::vector<float>& heights, float sensor_z,
                       std::vector<octomap::OcTreeKey>& changed, unsigned threads = 1,
                       std::vector<TravOcTreeNode>* changed_leaves = nullptr,
                       std::vector<uint64_t>* clamped_misses = nullptr,
                       std::vector<uint64_t>* created_free = nullptr);

  /// Reads the node data after the header, refusing what OctoMap's reader silently accepts:
  /// a stream that ends early, a node deeper than the tree, more nodes than expectedNodes()
  /// (when set). On failure the tree is left empty, failbit is set and lastReadError() says why.
  std::istream& readData(std::istream& s) override;
  /// OctoMap's node stream (payload and child bits per node, depth first), serialised in
  /// memory and written at once.
  std::ostream& writeData(std::ostream& s) const override;
  /// The whole .ot file (OctoMap's header, then the nodes) in memory.
  std::string serialize() const;
  const std::string& lastReadError() const { return read_error_; }
  void setExpectedNodes(std::size_t n) { expected_nodes_ = n; }

  /// Reads a .ot file, checking the header (tree type, a positive finite resolution), the node
  /// count against the header's size and that nothing follows the data. A regular file is
  /// mapped and parsed in place.
  static Result<std::unique_ptr<TravOcTree>> readFile(const std::string& path);
  static Result<std::unique_ptr<TravOcTree>> readStream(std::istream& s, const std::string& name);

  /// Writes a .ot file atomically (util::writeFileAtomically), so that a crash never leaves a
  /// half-written map under `path`.
  Status writeFileAtomic(const std::string& path) const;

  /// Counts a touch at stamp_s on the node that holds `key` (the deepest one on its path) and
  /// keeps its last touch time [whole seconds, the latest of its touches] in the side table.
  /// Returns the node, or nullptr when the tree holds none for key.
  TravOcTreeNode* touch(const octomap::OcTreeKey& key, double stamp_s);
  /// The last touch time [s] of the node that holds `key`; 0 when it was never touched.
  uint32_t lastTouchSeconds(const octomap::OcTreeKey& key) const;

  /// OctoMap's figure (nodes, children arrays) plus the last-touch side table.
  std::size_t memoryUsage() const override;
  /// What the side table takes: its buckets and, per entry, its allocation.
  std::size_t sideTableMemoryUsage() const;
  /// Empties the tree and the side table.
  void clear();

  /// Number of leaf voxels of the finest level that a node at `depth` stands for.
  static uint64_t leafVolume(unsigned depth) { return uint64_t{1} << (3 * (16 - depth)); }

 protected:
  /// Registers the tree type once per program (OctoMap's static-member pattern).
  class StaticMemberInitializer {
   public:
    StaticMemberInitializer();
    void ensureLinking() {}
  };
  static StaticMemberInitializer trav_oc_tree_member_init_;

 private:
  // The side table's key: a node's key (OctoMap's, at its depth) and its depth.
  static uint64_t touchKey(const octomap::OcTreeKey& key, unsigned depth) {
    return uint64_t{key[0]} | uint64_t{key[1]} << 16 | uint64_t{key[2]} << 32 |
           uint64_t{depth} << 48;
  }
  /// The deepest node on key's path (nullptr if the path ends first), with its depth.
  TravOcTreeNode* searchWithDepth(const octomap::OcTreeKey& key, unsigned& depth) const;
  /// Stores what a node read from a file says of its last touch.
  void restoreLastTouch(const TravOcTreeNode* node, const octomap::OcTreeKey& key, unsigned depth,
                        uint32_t last_touch_s);
  bool readNodeRecurs(TravOcTreeNode* node, std::istream& s, const octomap::OcTreeKey& key,
                      unsigned depth);
  bool readNodeRecurs(TravOcTreeNode* node, const char*& p, const char* end,
                      const octomap::OcTreeKey& key, unsigned depth);
  bool readNode(TravOcTreeNode* node, const char* p, const octomap::OcTreeKey& key, unsigned depth,
                unsigned char& children);
  /// Where the writer puts nodes: [p, end) is free; `room` is called when a node would not
  /// fit, and must leave room for at least one (by writing out or growing the buffer).
  struct NodeOut {
    char* p = nullptr;
    char* end = nullptr;
    std::function<void(NodeOut&)> room;
  };
  void writeNodeRecurs(const TravOcTreeNode* node, NodeOut& out, const octomap::OcTreeKey& key,
                       unsigned depth) const;
  /// OctoMap's .ot header, as AbstractOcTree::write prints it.
  std::string header() const;
  octomap::OcTreeKey rootKey() const {
    return octomap::OcTreeKey(tree_max_val, tree_max_val, tree_max_val);
  }
  /// A tree of the header's type, size and resolution from the node data in [begin, end).
  static Result<std::unique_ptr<TravOcTree>> readBody(const std::string& name,
                                                      const std::string& id, std::size_t size,
                                                      double res, const char* begin,
                                                      const char* end);
  /// Reads the nodes from memory; bytes left over are reported through `rest`.
  bool readDataFrom(const char* begin, const char* end, const char*& rest);
  struct BatchContext;
  struct BatchPlan;
  void applyKeyUpdatesRecurs(TravOcTreeNode* node, bool just_created, unsigned depth,
                             const KeyUpdate* begin, const KeyUpdate* end, BatchContext& ctx);
  /// Cuts a batch into subtrees of at most `grain` updates (the threads' tasks), making the
  /// nodes above them on the way; those nodes are finished once the tasks are done.
  void planKeyUpdates(TravOcTreeNode* node, bool just_created, unsigned depth,
                      const KeyUpdate* begin, const KeyUpdate* end, std::ptrdiff_t grain,
                      float clamp_min, BatchPlan& plan);
  /// A pruned leaf that only misses into clamped free space reach: nothing to do below it.
  static bool onlyNoopMisses(const TravOcTreeNode* node, const KeyUpdate* begin,
                             const KeyUpdate* end, float clamp_min);
  /// An inner node after its children: pruned, or given their maximum.
  void finishKeyUpdates(TravOcTreeNode* node);
  /// Last touch [s] of the touched nodes, by touchKey: rare, so kept out of every node. An
  /// entry means something only while its node's touch count is not 0.
  std::unordered_map<uint64_t, uint32_t> last_touch_;
  std::string read_error_;
  std::size_t expected_nodes_ = 0;
  std::size_t nodes_read_ = 0;
};

}  // namespace octotrav
