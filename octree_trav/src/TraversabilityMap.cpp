#include "octree_trav/TraversabilityMap.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "octree_trav/ChangedColumns.h"
#include "octree_trav/ColumnInference.h"
#include "octree_trav/MortonKey.h"
#include "octree_trav/ParallelFor.h"
#include "octree_trav/PassOverRule.h"
#include "octree_trav/PredictionMemo.h"
#include "octree_trav/TreePathCursor.h"
#include "octree_trav/TreeSearchBatch.h"

namespace octotrav {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

uint64_t packKey(const octomap::OcTreeKey& k) {
  return (static_cast<uint64_t>(k[0]) << 32) | (static_cast<uint64_t>(k[1]) << 16) | k[2];
}

// What the estimator reads of a voxel (TraversabilityEstimator::estimate): its height, its
// endpoint count up to saturation (and whether it has any, for the pass-over rule), its
// flags and touches. Equal inputs give equal estimates, here and around it.
bool sameEstimatorInput(const IndexedVoxel& a, const IndexedVoxel& b, int n_sat) {
  const auto eff = [n_sat](uint16_t n) { return std::min<int>(n, n_sat); };
  const bool same_but_count = a.z == b.z &&
                              (a.flags & ~kFlagSurface) == (b.flags & ~kFlagSurface) &&
                              a.touches == b.touches;
  // An estimate weighs a voxel by its endpoint count only where the voxel supports it (a
  // surface voxel): below another voxel the count changes nothing (a wall's voxels, re-measured
  // scan after scan). `a` is the voxel as the index held it, surface bit included; a voxel that
  // becomes a surface voxel in this scan does so through a change just above it, which
  // recomputes its readers anyway.
  if (!a.surface()) return same_but_count;
  return same_but_count && eff(a.n) == eff(b.n) && (a.n > 0) == (b.n > 0);
}

void configureTree(TravOcTree& tree, const RobotParams& p) {
  tree.setProbHit(p.prob_hit);
  tree.setProbMiss(p.prob_miss);
  tree.setClampingThresMin(p.clamp_min);
  tree.setClampingThresMax(p.clamp_max);
}

std::unique_ptr<TravOcTree> makeTree(const RobotParams& p) {
  Status st = p.validate();
  if (!st) throw std::invalid_argument(st.message());
  auto tree = std::make_unique<TravOcTree>(p.resolution_m);
  configureTree(*tree, p);
  return tree;
}

RobotParams withResolution(RobotParams p, double res) {
  p.resolution_m = res;
  return p;
}

}  // namespace

TraversabilityMap::TraversabilityMap(const RobotParams& params)
    : params_(params),
      tree_(makeTree(params)),
      estimator_(params, params.resolution_m),
      free_depth_(std::make_unique<ColumnFreeDepth>()),
      inserter_(tree_->getResolution()),
      memo_(std::make_unique<PredictionMemo>(estimator_.readRadiusVoxels(), tree_->getResolution(),
                                             params_.clearance_height_m)) {
  estimator_.setFreeSpace(free_depth_.get(), tree_.get());
  footprint_reach_ = footprintReach();
}

TraversabilityMap::TraversabilityMap(const RobotParams& params, std::unique_ptr<TravOcTree> tree)
    : params_(withResolution(params, tree->getResolution())),
      tree_(std::move(tree)),
      estimator_(params_, params_.resolution_m),
      free_depth_(std::make_unique<ColumnFreeDepth>()),
      inserter_(tree_->getResolution()),
      memo_(std::make_unique<PredictionMemo>(estimator_.readRadiusVoxels(), tree_->getResolution(),
                                             params_.clearance_height_m)) {
  estimator_.setFreeSpace(free_depth_.get(), tree_.get());
  configureTree(*tree_, params_);
  footprint_reach_ = footprintReach();
  rebuildIndex();
}

Result<std::unique_ptr<TraversabilityMap>> TraversabilityMap::load(const std::string& path,
                                                                   const RobotParams& params) {
  auto tree = TravOcTree::readFile(path);
  if (!tree) return tree.status();
  try {
    return std::make_unique<TraversabilityMap>(params, std::move(tree.value()));
  } catch (const std::exception& e) {
    return Status::invalid(std::string("TraversabilityMap::load: '") + path + "': " + e.what());
  }
}

Status TraversabilityMap::save(const std::string& path) const {
  if (traversabilityPending()) {
    // The file keeps scores as they are and a load does not recompute them: saving now would
    // store stale scores for good.
    return Status(StatusCode::kFailedPrecondition,
                  "TraversabilityMap::save: " + std::to_string(pending_scans_) +
                      " scan(s) not yet folded into the traversability scores; call "
                      "refreshTraversability() first");
  }
  return tree_->writeFileAtomic(path);
}

TravOcTree& TraversabilityMap::mutableTree() {
  inserter_.onExternalWrite(TreeWrite::anywhere());
  return *tree_;
}

void TraversabilityMap::clear() {
  tree_->clear();
  free_depth_->clear();
  pending_depth_.clear();
  inserter_.onExternalWrite(TreeWrite::anywhere());
  index_.clear();
  memo_->clear();
  forgetFootprints();
  last_changed_.clear();
  pending_.clear();
  pending_scans_ = 0;
  ++revision_;
}

IndexedVoxel TraversabilityMap::indexedFrom(const octomap::OcTreeKey& key,
                                            const TravOcTreeNode& node) const {
  IndexedVoxel v;
  v.kx = key[0];
  v.ky = key[1];
  v.kz = key[2];
  v.n = node.pointCount();
  const double c = tree_->keyToCoord(key[2]);
  const double half = 0.5 * tree_->getResolution();
  // Heights enter the geometry quantised (res / 16, far below the range noise), so that a new
  // sample that barely moves a well-measured voxel's mean changes nothing downstream and
  // recomputes nothing; a full recomputation reads the same quantised value.
  const double zm = node.hasHeight() ? std::clamp<double>(node.zMean(), c - half, c + half) : c;
  const double q = tree_->getResolution() / 16.0;
  v.z = static_cast<float>(c - half + q * std::round((zm - (c - half)) / q));
  v.flags = static_cast<uint8_t>(node.flags() & ~(kFlagSurface | kFlagLocalSupport));
  v.touches = node.touchCount();
  v.t_q = node.scoreQuantized();
  v.sigma2 = node.sigma2();
  v.node_bits = nodeBits(node);
  return v;
}

uint8_t TraversabilityMap::nodeBits(const TravOcTreeNode& node) {
  return static_cast<uint8_t>(
      (node.isSurfaceFlag() ? IndexedVoxel::kNodeSurface : 0) |
      ((node.flags() & kFlagLocalSupport) ? IndexedVoxel::kNodeLocalSupport : 0));
}

uint16_t TraversabilityMap::reachOf(const VoxelEstimate& e) const {
  // Non-surface voxels read only their own column (the voxel above): reach 0.
  const double r_vox = e.surface ? e.support_radius_m / tree_->getResolution() : 0.0;
  return static_cast<uint16_t>(std::min(65534.0, std::ceil(r_vox - 1e-6)));
}

uint16_t TraversabilityMap::footprintReach() const {
  VoxelEstimate e;
  e.surface = true;
  e.support_radius_m = static_cast<float>(params_.footprint_radius_m);
  return reachOf(e);
}

IndexedVoxel* TraversabilityMap::updateSurfaceBit(const octomap::OcTreeKey& key) {
  IndexedVoxel* v = index_.findMutable(key);
  if (!v) return nullptr;
  if (TraversabilityEstimator::isSurface(index_, key)) {
    v->flags |= kFlagSurface;
  } else {
    v->flags = static_cast<uint8_t>(v->flags & ~kFlagSurface);
  }
  return v;
}

TraversabilityMap::StepLevels TraversabilityMap::stepLevels() const {
  return {static_cast<int>(std::floor(params_.step_critical_m / resolution())),
          static_cast<int>(std::ceil(params_.step_critical_m / resolution())) + 2};
}

void TraversabilityMap::noteDepthChange(uint16_t kx, uint16_t ky, uint16_t before, uint16_t after) {
  if (before == after) return;
  // A voxel v probes the level just below its step limit (dropProbeLevel): it depends on the
  // change when that level lies between the two depths. v.kz is the probe level plus about
  // step / res; the bounds are widened by the rounding of v's height within its voxel.
  const auto [s_lo, s_hi] = stepLevels();
  const int lo = std::min(before, after), hi = std::max(before, after);
  pending_depth_.push_back(
      DepthChange{kx, ky, lo + s_lo, hi == ColumnFreeDepth::kNone ? 65535 : hi + s_hi});
}

void TraversabilityMap::noteFree(const octomap::OcTreeKey& k) {
  const uint16_t before = free_depth_->lower(k);
  if (k[2] >= before) return;
  noteDepthChange(k[0], k[1], before, k[2]);
}

void TraversabilityMap::noteFirstSeen(const octomap::OcTreeKey& k) {
  // A drop probe reads a column free at v's own level and at its probe level (and the column's
  // depth, noted apart). Space first seen free at k is the one for voxels at k's level when the
  // column reaches their probe level, and the other for voxels a step above when their level
  // there is free: only those can see it.
  const auto [s_lo, s_hi] = stepLevels();
  const int kz = k[2];
  // Most space first seen lies where no voxel of those levels is near (the air over a floor).
  const int r = static_cast<int>(std::ceil(params_.footprint_radius_m / resolution()));
  const auto near = [&](int lo, int hi) {
    const int b = VoxelIndex::kCellBits;
    for (int cy = (k[1] - r) >> b; cy <= (k[1] + r) >> b; ++cy) {
      for (int cx = (k[0] - r) >> b; cx <= (k[0] + r) >> b; ++cx) {
        if (index_.cellMayHold(cx, cy, lo, hi)) return true;
      }
    }
    return false;
  };
  if (free_depth_->lowest(k[0], k[1]) + s_lo <= kz + 1 && near(kz, kz + 1)) {
    pending_depth_.push_back(DepthChange{k[0], k[1], kz, kz + 1});
  }
  if (!near(kz + s_lo, std::min(65535, kz + s_hi))) return;
  for (int j = s_lo - 1; j <= s_hi && kz + j <= 65535; ++j) {
    const TravOcTreeNode* n =
        tree_->search(octomap::OcTreeKey(k[0], k[1], static_cast<uint16_t>(kz + j)));
    if (n && !tree_->isNodeOccupied(n)) {
      pending_depth_.push_back(DepthChange{k[0], k[1], kz + s_lo, std::min(65535, kz + s_hi)});
      break;
    }
  }
}

void TraversabilityMap::noteOccupied(const octomap::OcTreeKey& k) {
  const uint16_t before = free_depth_->lowest(k[0], k[1]);
  if (k[2] != before) return;
  // The next free voxel up the column, unknown space skipped a whole missing node at a time.
  const unsigned depth = tree_->getTreeDepth();
  unsigned kz = k[2] + 1u;
  uint16_t after = ColumnFreeDepth::kNone;
  while (kz <= 65535u) {
    const octomap::OcTreeKey q(k[0], k[1], static_cast<uint16_t>(kz));
    const TravOcTreeNode* node = tree_->getRoot();
    unsigned d = 0;
    while (node && d < depth && tree_->nodeHasChildren(node)) {
      const unsigned pos = octomap::computeChildIdx(q, static_cast<int>(depth - 1 - d));
      node = tree_->nodeChildExists(node, pos) ? tree_->getNodeChild(node, pos) : nullptr;
      ++d;
    }
    if (node && !tree_->isNodeOccupied(node)) {
      after = static_cast<uint16_t>(kz);
      break;
    }
    // The node at depth d holds 2^(depth - d) levels: the rest of them are skipped.
    const unsigned span = 1u << (depth - d);
    kz = (kz & ~(span - 1u)) + span;
  }
  free_depth_->set(k[0], k[1], after);
  noteDepthChange(k[0], k[1], before, after);
}

void TraversabilityMap::rebuildFreeDepth() {
  free_depth_->clear();
  pending_depth_.clear();
  const unsigned depth = tree_->getTreeDepth();
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    if (tree_->isNodeOccupied(*it)) continue;
    // A free leaf stands for a cube: each of its columns is free from its lowest level.
    const octomap::OcTreeKey base = it.getIndexKey();
    const int n = 1 << (depth - it.getDepth());
    for (int dy = 0; dy < n; ++dy) {
      for (int dx = 0; dx < n; ++dx) {
        const octomap::OcTreeKey k(static_cast<uint16_t>(base[0] + dx),
                                   static_cast<uint16_t>(base[1] + dy), base[2]);
        if (k[2] < free_depth_->lowest(k[0], k[1])) free_depth_->set(k[0], k[1], k[2]);
      }
    }
  }
}

void TraversabilityMap::rebuildIndex() {
  inserter_.onExternalWrite(TreeWrite::anywhere());  // a tree the batches did not make
  rebuildFreeDepth();
  index_.clear();
  memo_->clear();
  forgetFootprints();
  std::vector<octomap::OcTreeKey> keys;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    const unsigned depth = it.getDepth();
    const octomap::OcTreeKey base = it.getIndexKey();
    if (depth == tree_->getTreeDepth()) {
      index_.upsert(indexedFrom(base, *it));
      keys.push_back(base);
      continue;
    }
    // A pruned occupied node stands for many leaves; expand it (bounded: 4 levels at most).
    const unsigned levels = tree_->getTreeDepth() - depth;
    if (levels > 4) continue;
    const int n = 1 << levels;
    for (int dx = 0; dx < n; ++dx)
      for (int dy = 0; dy < n; ++dy)
        for (int dz = 0; dz < n; ++dz) {
          octomap::OcTreeKey k(static_cast<uint16_t>(base[0] + dx),
                               static_cast<uint16_t>(base[1] + dy),
                               static_cast<uint16_t>(base[2] + dz));
          index_.upsert(indexedFrom(k, *it));
          keys.push_back(k);
        }
  }
  // The stored estimates are current (save() refuses while scans are pending): where a node
  // says how far its estimate read, its reach is known, and the first update after a load
  // recomputes what a change can alter, not everything within the largest support of it. A
  // scored surface voxel whose support grew keeps an unknown reach (recomputed by any change
  // nearby); so does a voxel whose stored surface flag disagrees with its column.
  for (const auto& k : keys) {
    IndexedVoxel* v = updateSurfaceBit(k);
    if (!v) continue;
    const bool surface = v->surface();
    if (surface && v->node_bits == (IndexedVoxel::kNodeSurface | IndexedVoxel::kNodeLocalSupport) &&
        v->t_q != TravOcTreeNode::kNoScore) {
      v->reach = footprint_reach_;
    } else if (!surface && v->node_bits == 0 && v->t_q == TravOcTreeNode::kNoScore) {
      v->reach = 0;
    }
  }
}

template <typename NodeOf>
bool TraversabilityMap::writeEstimateWith(IndexedVoxel* v, const VoxelEstimate& e,
                                          NodeOf&& node_of) {
  const uint16_t reach = reachOf(e);
  // A score whose support stayed at the footprint says so in its node, for a map loaded later.
  const bool local = e.surface && reach <= footprint_reach_;
  const uint8_t bits = static_cast<uint8_t>((e.surface ? IndexedVoxel::kNodeSurface : 0) |
                                            (local ? IndexedVoxel::kNodeLocalSupport : 0));
  // The index entry mirrors what the node holds (set from it when indexed, and on each write
  // here): an estimate that would leave the node as it is needs no tree look-up (many of a
  // scan's do: a wall's voxels, ground re-measured).
  const uint16_t t_q = e.surface ? TravOcTreeNode::quantiseScore(e.t) : TravOcTreeNode::kNoScore;
  const uint16_t s_q =
      e.surface ? TravOcTreeNode::quantiseSigma2(e.sigma2) : TravOcTreeNode::kNoSigma2;
  if (v->node_bits == bits && v->t_q == t_q && TravOcTreeNode::quantiseSigma2(v->sigma2) == s_q) {
    v->reach = reach;
    return false;
  }
  TravOcTreeNode* node = node_of();
  if (!node) return false;
  const uint16_t old_t = node->scoreQuantized();
  const float old_s = node->sigma2();
  const uint8_t old_f = node->flags();
  if (e.surface) {
    node->setScore(e.t);
    node->setSigma2(e.sigma2);
    const uint8_t f = static_cast<uint8_t>(node->flags() | kFlagSurface);
    node->setFlags(local ? static_cast<uint8_t>(f | kFlagLocalSupport)
                         : static_cast<uint8_t>(f & ~kFlagLocalSupport));
  } else {
    node->clearTraversability();
  }
  v->t_q = node->scoreQuantized();
  v->sigma2 = node->sigma2();
  v->node_bits = nodeBits(*node);
  v->reach = reach;
  const bool same_sigma =
      (std::isnan(old_s) && std::isnan(node->sigma2())) || old_s == node->sigma2();
  // The local-support bit is the map's own bookkeeping, not part of the answer.
  const uint8_t answer_flags = static_cast<uint8_t>(~kFlagLocalSupport);
  return old_t != node->scoreQuantized() || !same_sigma ||
         (old_f & answer_flags) != (node->flags() & answer_flags);
}

bool TraversabilityMap::writeEstimate(IndexedVoxel* v, const VoxelEstimate& e,
                                      TreePathCursor& nodes) {
  return writeEstimateWith(v, e, [&] { return nodes.search(v->key()); });
}

bool TraversabilityMap::writeEstimate(IndexedVoxel* v, const VoxelEstimate& e,
                                      TravOcTreeNode* node) {
  return writeEstimateWith(v, e, [node] { return node; });
}

std::size_t TraversabilityMap::recomputeDirty(const std::vector<octomap::OcTreeKey>& changed,
                                              const std::vector<DepthChange>& depth) {
  // Cells (8 x 8 columns) near a change, with the kz range that may depend on it. A voxel's
  // estimate reads voxels within readRadiusVoxels() and kz in [kz - band, kz + up]; so a change
  // at kz_c matters to voxels with kz in [kz_c - up, kz_c + band].
  struct Range {
    int lo, hi;
  };
  std::unordered_map<uint32_t, Range> changed_cells;
  for (const auto& k : changed) {
    const uint32_t c = VoxelIndex::cellOf(k[0], k[1]);
    auto it = changed_cells.find(c);
    if (it == changed_cells.end()) {
      changed_cells.emplace(c, Range{k[2], k[2]});
    } else {
      it->second.lo = std::min<int>(it->second.lo, k[2]);
      it->second.hi = std::max<int>(it->second.hi, k[2]);
    }
  }
  // A column whose free depth changed matters to the voxels of the levels it names whose
  // footprint holds it (their drop probes): a change of those levels in that column.
  std::vector<octomap::OcTreeKey> columns_changed;
  if (!depth.empty()) {
    columns_changed.reserve(changed.size() + depth.size());
    columns_changed.assign(changed.begin(), changed.end());
    for (const DepthChange& d : depth) {
      columns_changed.emplace_back(d.kx, d.ky, static_cast<uint16_t>(d.lo));
      const uint32_t c = VoxelIndex::cellOf(d.kx, d.ky);
      // Widened back by what the loop below adds to a change's levels.
      const int lo = d.lo + estimator_.upKeys(), hi = d.hi - estimator_.downKeys();
      auto it = changed_cells.find(c);
      if (it == changed_cells.end()) {
        changed_cells.emplace(c, Range{lo, hi});
      } else {
        it->second.lo = std::min(it->second.lo, lo);
        it->second.hi = std::max(it->second.hi, hi);
      }
    }
  }
  const int cell = 1 << VoxelIndex::kCellBits;
  const int reach = static_cast<int>(std::ceil(estimator_.readRadiusVoxels() / cell)) + 1;
  // Per dirty cell: the kz range and a lower bound of the horizontal distance [voxel edges]
  // from any of its columns to any changed column. A voxel whose last estimate read only
  // within `reach` of itself cannot be changed by anything farther (its growth decisions were
  // taken on that data alone), so only voxels with reach >= that bound are recomputed.
  const int side = 2 * reach + 1;
  std::vector<int> cell_dist(static_cast<std::size_t>(side) * side);
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const int gx = std::max(0, std::abs(dx) - 1) * cell,
                gy = std::max(0, std::abs(dy) - 1) * cell;
      cell_dist[static_cast<std::size_t>(dy + reach) * side + (dx + reach)] =
          static_cast<int>(std::floor(std::sqrt(double(gx) * gx + double(gy) * gy)));
    }
  }
  dirty_.clear();
  for (const auto& kv : changed_cells) {
    const int cx = static_cast<int>(kv.first >> 16), cy = static_cast<int>(kv.first & 0xFFFF);
    const int lo = kv.second.lo - estimator_.upKeys(), hi = kv.second.hi + estimator_.downKeys();
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        dirty_.add(cx + dx, cy + dy, lo, hi,
                   cell_dist[static_cast<std::size_t>(dy + reach) * side + (dx + reach)]);
      }
    }
  }
  // Then, per voxel, whether a changed column lies within its own reach.
  // Most surface voxels' last estimate stayed at the footprint: the disc it read (not the disc
  // of its reach, rounded up to whole columns) is kept as a bitmap.
  const ChangedColumns columns(depth.empty() ? changed : columns_changed,
                               estimator_.footprintDiscD2());
  struct DirtyCell {
    int cx, cy;
    DirtyCells::Range range;
  };
  std::vector<DirtyCell> cells;
  dirty_.forEach([&](int cx, int cy, const DirtyCells::Range& r) {
    cells.push_back(DirtyCell{cx, cy, r});
  });
  // The cells in contiguous shares, several per thread, taken as the threads finish (the
  // cells near the robot hold most of the voxels), each into a list of its own; the lists are
  // joined in share order, so the order is the cells' whatever the threads.
  const std::size_t shares =
      threads_ > 1
          ? std::max<std::size_t>(1, std::min<std::size_t>(8 * threads_, cells.size() / 64))
          : 1;
  std::vector<std::vector<const IndexedVoxel*>> parts(shares);
  parallelForBalanced(
      shares, threads_,
      [&](std::size_t k) {
        std::vector<const IndexedVoxel*>& out = parts[k];
        const std::size_t a = cells.size() * k / shares, b = cells.size() * (k + 1) / shares;
        for (std::size_t c = a; c < b; ++c) {
          const DirtyCell& dc = cells[c];
          const int dist = dc.range.dist;
          // A column's voxels come together and mostly share their reach: one disc test each.
          int last_x = -1, last_y = -1, last_r = -1;
          bool last_hit = false;
          index_.forEachInCell(dc.cx, dc.cy, dc.range.lo, dc.range.hi, [&](const IndexedVoxel& v) {
            // The estimate read columns within v.reach of v (a disc): only a change inside
            // that disc can change it.
            const int r = static_cast<int>(v.reach);
            if (r + 1 < dist) return;
            // Not a surface voxel, and its node says so already: its estimate is that again
            // (whatever changed around it) and writes nothing. A wall's voxels, re-measured.
            if (!v.surface() && v.node_bits == 0 && v.t_q == TravOcTreeNode::kNoScore &&
                std::isnan(v.sigma2)) {
              return;
            }
            if (v.reach != 0xFFFF && (v.kx != last_x || v.ky != last_y || r != last_r)) {
              last_x = v.kx;
              last_y = v.ky;
              last_r = r;
              last_hit = r == footprint_reach_ ? columns.anyWithinKeptDisc(v.kx, v.ky)
                                               : columns.anyWithinDisc(v.kx, v.ky, r);
            }
            if (v.reach == 0xFFFF || last_hit) out.push_back(&v);
          });
        }
      },
      1, 1);
  // Pointers into the index: nothing is inserted or erased until the estimates are written.
  std::vector<const IndexedVoxel*> todo;
  if (shares == 1) {
    todo = std::move(parts[0]);
  } else {
    std::size_t total = 0;
    for (const auto& p : parts) total += p.size();
    todo.reserve(total);
    for (const auto& p : parts) todo.insert(todo.end(), p.begin(), p.end());
  }
  std::vector<VoxelEstimate> results;
  bool replayed = false;
  if (replay_ && replay_->cursor_ < replay_->batches_.size()) {
    EstimateLog::Batch& b = replay_->batches_[replay_->cursor_++];
    replayed = b.keys.size() == todo.size() && b.results.size() == todo.size();
    for (std::size_t i = 0; replayed && i < todo.size(); ++i) {
      replayed = b.keys[i] == todo[i]->key();
    }
    if (replayed) {
      results = std::move(b.results);
      ++replay_->replayed_;
    }
  }
  // Each estimate is written on its thread, within the window of items it was made in: writing
  // touches only the voxel's own node and index entry, which no estimate reads (they read
  // heights, counts and flags), and the tree look-ups are chains of cache misses worth sharing
  // out.
  // Per voxel: whether its answer changed (kChanged), and what kind of estimate it was.
  constexpr uint8_t kChanged = 1, kFootprint = 2, kGrown = 4;
  // Stayed at the footprint: the same test as the node's local-support flag (writeEstimate).
  const auto outcome = [&](const VoxelEstimate& e, bool changed_answer) {
    uint8_t o = changed_answer ? kChanged : 0;
    if (e.surface) o |= reachOf(e) <= footprint_reach_ ? kFootprint : kGrown;
    return o;
  };
  std::vector<uint8_t> answer_changed(todo.size(), 0);
  // An estimate that leaves its node as it is is settled at once; the
  // others wait for the end of their window of items, whose nodes each thread then finds all
  // at once (their cache misses overlap). The threads take windows whole (the grain below is
  // one window), so a window's items are all its thread's.
  constexpr std::size_t kWindow = 64;
  struct NodeWindow {
    std::size_t count = 0;
    std::size_t items[kWindow];
    VoxelEstimate estimates[kWindow];
  };
  const auto window = [] { return NodeWindow{}; };
  const auto settle = [&](NodeWindow& w, std::size_t i, const VoxelEstimate& e) {
    bool needs_node = false;
    const bool changed =
        writeEstimateWith(const_cast<IndexedVoxel*>(todo[i]), e, [&]() -> TravOcTreeNode* {
          needs_node = true;
          return nullptr;
        });
    if (needs_node) {
      w.items[w.count] = i;
      w.estimates[w.count++] = e;
    } else {
      answer_changed[i] = outcome(e, changed);
    }
    if (w.count > 0 && (i % kWindow == kWindow - 1 || i + 1 == todo.size())) {
      octomap::OcTreeKey keys[kWindow];
      TravOcTreeNode* nodes[kWindow];
      for (std::size_t j = 0; j < w.count; ++j) keys[j] = todo[w.items[j]]->key();
      searchTreeBatch(*tree_, keys, w.count, nodes);
      for (std::size_t j = 0; j < w.count; ++j) {
        const std::size_t k = w.items[j];
        answer_changed[k] =
            outcome(w.estimates[j],
                    writeEstimate(const_cast<IndexedVoxel*>(todo[k]), w.estimates[j], nodes[j]));
      }
      w.count = 0;
    }
  };
  if (!replayed && replay_) ++replay_->mismatches_;
  // Each surface voxel's kept footprint (slots looked up by the threads at once, then the
  // voxels without one given a slot on this thread: nothing is inserted while they run).
  std::vector<uint32_t> slots;
  bool emptied = false;
  const bool folding = foldingChanges();
  // The changes since the last update, as they were and are, for the footprints kept (not
  // needed where the estimates are replayed).
  const ChangedVoxels changes = takeChanges(folding && !replayed);
  // An update of more voxels than the table holds keeps none (estimated anew).
  if (folding && !replayed && todo.size() > footprints_.maxStates()) {
    footprints_.clear();
    emptied = true;
  } else if (folding && !replayed) {
    std::vector<uint64_t> keys(todo.size());
    const auto keyOf = [&](std::size_t i) {
      return FootprintStateCache::packKey(todo[i]->kx, todo[i]->ky, todo[i]->kz);
    };
    // Mostly the keys are made by the threads that look them up (each reads its items' index
    // entries once).
    const bool full = !footprints_.fits(todo.size());
    if (full) {
      // Full: only the footprints this update folds into stay (the copy that replays it keeps
      // the same ones: it empties its table and takes this batch's).
      for (std::size_t i = 0; i < todo.size(); ++i) keys[i] = keyOf(i);
      footprints_.retainOnly(keys);
      emptied = true;
    }
    slots.resize(todo.size());
    // A voxel no longer surface is looked up too: its estimate leaves its footprint invalid.
    // A surface voxel with none is marked for a slot, so that the inserts after read no index
    // entry again.
    constexpr uint32_t kToInsert = FootprintStateCache::kNone - 1;
    parallelFor(todo.size(), threads_, [&](std::size_t i) {
      if (!full) keys[i] = keyOf(i);
      const uint32_t slot = footprints_.find(keys[i]);
      slots[i] = slot == FootprintStateCache::kNone && todo[i]->surface() ? kToInsert : slot;
    });
    for (std::size_t i = 0; i < todo.size(); ++i) {
      if (slots[i] == kToInsert) slots[i] = footprints_.insert(keys[i]);
    }
  } else if (replayed) {
    // The estimates were made by the copy that recorded them: keep what it kept.
    EstimateLog::Batch& b = replay_->batches_[replay_->cursor_ - 1];
    if (!folding || b.footprints_emptied) footprints_.clear();
    if (folding) {
      if (!footprints_.fits(b.footprints.size())) footprints_.clear();
      for (const auto& [key, st] : b.footprints) {
        uint32_t slot = footprints_.find(key);
        if (slot == FootprintStateCache::kNone) slot = footprints_.insert(key);
        footprints_.set(slot, st);
      }
    }
  }
  // Per voxel: how its estimate came (TraversabilityEstimator::Folded), and how the capacity
  // of its grown discs changed (the cache's memory count).
  std::vector<uint8_t> how(slots.size(), 0);
  std::vector<int16_t> grown_delta(slots.size(), 0);
  const auto estimateOf = [&](std::size_t i) {
    if (slots.empty() || slots[i] == FootprintStateCache::kNone) {
      return estimator_.estimate(index_, *todo[i]);
    }
    // The footprints lie apart in memory, each a few cache lines: the one four items on is
    // fetched while this one is folded (a thread runs its items in order).
    if (const std::size_t j = i + 4; j < slots.size() && slots[j] != FootprintStateCache::kNone) {
      const char* next = reinterpret_cast<const char*>(&footprints_.at(slots[j]));
      for (std::size_t line = 0; line < sizeof(FootprintState); line += 64) {
        __builtin_prefetch(next + line);
      }
    }
    FootprintState& st = footprints_.at(slots[i]);
    const std::size_t capacity = st.grown.capacity();
    TraversabilityEstimator::Folded folded = TraversabilityEstimator::Folded::kAnew;
    const VoxelEstimate e = st.valid
                                ? estimator_.estimateFolding(index_, *todo[i], st, changes, &folded)
                                : estimator_.estimate(index_, *todo[i], &st);
    how[i] = static_cast<uint8_t>(folded);
    grown_delta[i] = static_cast<int16_t>(static_cast<std::ptrdiff_t>(st.grown.capacity()) -
                                          static_cast<std::ptrdiff_t>(capacity));
    return e;
  };
  if (replayed) {
    parallelForBalancedWith(
        todo.size(), threads_, window,
        [&](NodeWindow& w, std::size_t i) { settle(w, i, results[i]); }, kWindow);
  } else if (record_) {
    results.resize(todo.size());
    parallelForBalancedWith(
        todo.size(), threads_, window,
        [&](NodeWindow& w, std::size_t i) {
          results[i] = estimateOf(i);
          settle(w, i, results[i]);
        },
        kWindow);
  } else {
    // Nothing keeps the estimates: each is written and dropped (no list of them to fill).
    parallelForBalancedWith(
        todo.size(), threads_, window,
        [&](NodeWindow& w, std::size_t i) { settle(w, i, estimateOf(i)); }, kWindow);
  }
  if (record_) {
    EstimateLog::Batch b;
    b.keys.reserve(todo.size());
    for (const IndexedVoxel* v : todo) b.keys.push_back(v->key());
    b.results = results;
    b.footprints_emptied = emptied;
    for (std::size_t i = 0; i < slots.size(); ++i) {
      if (slots[i] == FootprintStateCache::kNone) continue;
      const IndexedVoxel& v = *todo[i];
      b.footprints.emplace_back(FootprintStateCache::packKey(v.kx, v.ky, v.kz),
                                footprints_.at(slots[i]));
    }
    record_->batches_.push_back(std::move(b));
  }
  last_folded_ = last_folded_grown_ = 0;
  std::ptrdiff_t grown = 0;
  for (std::size_t i = 0; i < how.size(); ++i) {
    last_folded_ += how[i] != static_cast<uint8_t>(TraversabilityEstimator::Folded::kAnew);
    last_folded_grown_ += how[i] == static_cast<uint8_t>(TraversabilityEstimator::Folded::kGrown);
    grown += grown_delta[i];
  }
  footprints_.addGrownCapacity(grown);
  last_gathered_ = todo.size() - last_folded_;
  const std::size_t first_changed = last_changed_.size();
  for (std::size_t i = 0; i < todo.size(); ++i) {
    if (answer_changed[i] & kChanged) last_changed_.push_back(todo[i]->key());
    last_footprint_ += (answer_changed[i] & kFootprint) != 0;
    last_grown_ += (answer_changed[i] & kGrown) != 0;
  }
  // A score that changed changes the predictions that read it (a score is written only with a
  // change of the answer).
  memo_->forgetAround(last_changed_.data() + first_changed,
                      last_changed_.data() + last_changed_.size());
  return todo.size();
}

std::size_t TraversabilityMap::refreshKeys(const std::vector<octomap::OcTreeKey>& keys) {
  indexChanges(keys);
  return updatePending();
}

void TraversabilityMap::setRefreshEvery(unsigned scans) { refresh_every_ = scans; }

std::size_t TraversabilityMap::refreshTraversability() {
  if (!traversabilityPending()) {
    pending_scans_ = 0;
    return 0;
  }
  // Called on its own (not from a scan), the update is a change of its own: a caller that
  // publishes lastChangedVoxels() must see this update's voxels, not the last scan's again.
  last_changed_.clear();
  const std::size_t n = updatePending();
  ++revision_;
  return n;
}

std::size_t TraversabilityMap::updatePending() {
  pending_scans_ = 0;
  last_footprint_ = last_grown_ = 0;
  if (!traversabilityPending()) {
    before_.clear();
    return 0;
  }
  // Scans in a row change the same places (the rings move a little each scan): one key once.
  std::sort(pending_.begin(), pending_.end(),
            [](const auto& a, const auto& b) { return packKey(a) < packKey(b); });
  pending_.erase(std::unique(pending_.begin(), pending_.end()), pending_.end());
  const std::size_t n = recomputeDirty(pending_, pending_depth_);
  pending_.clear();
  pending_depth_.clear();
  return n;
}

void TraversabilityMap::indexChanges(const std::vector<octomap::OcTreeKey>& keys,
                                     const std::vector<TravOcTreeNode>* leaves) {
  // The insertion hands its keys over in strictly increasing Morton order: each once, no set
  // needed to drop repeats. Other callers' keys may repeat.
  if (leaves && leaves->size() != keys.size()) leaves = nullptr;  // not this batch's: search
  bool unique = true;
  for (std::size_t i = 1; i < keys.size() && unique; ++i) {
    unique = mortonOf(keys[i - 1]) < mortonOf(keys[i]);
  }
  std::unordered_set<uint64_t> seen;
  last_unchanged_ = 0;
  const bool folding = foldingChanges();
  std::vector<octomap::OcTreeKey> changed;
  changed.reserve(keys.size());
  const int n_sat = std::max(1, params_.saturation_points);
  // With the batch's leaves, each key once, the keys that change nothing the estimator reads
  // (most of them: re-measured voxels, and free ones that stay free) are found by the threads
  // at once: the index is only read, and an unchanged entry's count set (each key's own entry).
  // The rest are applied below, in order, as before.
  std::vector<uint8_t> unchanged;
  if (leaves && unique) {
    unchanged.assign(keys.size(), 0);
    parallelFor(keys.size(), threads_, [&](std::size_t i) {
      const TravOcTreeNode& node = (*leaves)[i];
      if (!tree_->isNodeOccupied(&node)) {
        unchanged[i] = index_.find(keys[i]) == nullptr;
        return;
      }
      const IndexedVoxel fresh = indexedFrom(keys[i], node);
      IndexedVoxel* old = index_.findMutable(keys[i]);
      if (old && sameEstimatorInput(*old, fresh, n_sat)) {
        old->n = fresh.n;
        unchanged[i] = 1;
      }
    });
  }
  // Nothing below creates or deletes a node.
  TreePathCursor nodes(*tree_);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const octomap::OcTreeKey& k = keys[i];
    if (!unique && !seen.insert(packKey(k)).second) continue;
    if (!unchanged.empty() && unchanged[i]) {
      ++last_unchanged_;
      continue;
    }
    changed.push_back(k);
    // The batch's copy of the leaf spares a search: a tree look-up here was mostly cache misses.
    TravOcTreeNode* searched = leaves ? nullptr : nodes.search(k);
    const TravOcTreeNode* node = leaves ? &(*leaves)[i] : searched;
    if (node && tree_->isNodeOccupied(node)) {
      const IndexedVoxel fresh = indexedFrom(k, *node);
      IndexedVoxel* old = index_.findMutable(k);
      if (old && sameEstimatorInput(*old, fresh, n_sat)) {
        // Re-measured but unchanged as the estimator sees it: nothing depends on the change.
        old->n = fresh.n;
        changed.pop_back();
        ++last_unchanged_;
        continue;
      }
      if (folding) noteBefore(k, old);
      if (!old) noteOccupied(k);
      index_.upsert(fresh);
    } else if (const IndexedVoxel* gone = index_.find(k)) {
      if (folding) noteBefore(k, gone);
      index_.erase(k);
      noteFree(k);
      // A voxel that stopped being occupied: it no longer answers anything.
      if (TravOcTreeNode* leaf = leaves ? nodes.search(k) : searched) {
        const bool was_scored = leaf->scoreQuantized() != TravOcTreeNode::kNoScore;
        leaf->clearTraversability();
        leaf->clearHeightStats();
        // With its payload gone the leaf's parent may merge, which a miss into any of its
        // leaves would do: none of them may be left out of a batch.
        inserter_.onExternalWrite(TreeWrite::leaf(k));
        if (was_scored) last_changed_.push_back(k);
      }
    } else {
      // Not occupied, before or now (a hit that left a free voxel free, as where rays pass
      // through a doorway or the ground's edge): estimates read occupied voxels only, so nothing
      // depends on it.
      changed.pop_back();
      ++last_unchanged_;
    }
  }
  for (const auto& k : changed) {
    updateSurfaceBit(k);
    if (k[2] == 0) continue;
    const octomap::OcTreeKey below(k[0], k[1], static_cast<uint16_t>(k[2] - 1));
    if (folding) {
      // A surface bit that flips changes what the voxel below weighs in its neighbours' sums.
      const IndexedVoxel* b = index_.find(below);
      if (b && b->surface() != TraversabilityEstimator::isSurface(index_, below))
        noteBefore(below, b);
    }
    updateSurfaceBit(below);
  }
  // Heights, counts, flags and surface bits of these columns (a surface bit changes only in a
  // changed voxel's column) are what predictions read besides scores.
  memo_->forgetAround(changed);
  pending_.insert(pending_.end(), changed.begin(), changed.end());
}

void TraversabilityMap::noteBefore(const octomap::OcTreeKey& key, const IndexedVoxel* v) {
  VoxelChange c;
  if (v) {
    c.before = *v;
    c.had_before = true;
  } else {
    c.before.kx = key[0];
    c.before.ky = key[1];
    c.before.kz = key[2];
  }
  before_.emplace_back(packKey(key), c);
}

ChangedVoxels TraversabilityMap::takeChanges(bool needed) {
  ChangedVoxels out;
  if (!needed) {
    before_.clear();
    return out;
  }
  // The first record of each key is how the last update left it.
  std::stable_sort(before_.begin(), before_.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<VoxelChange> changes;
  changes.reserve(before_.size());
  for (std::size_t i = 0; i < before_.size(); ++i) {
    if (i > 0 && before_[i].first == before_[i - 1].first) continue;
    VoxelChange c = before_[i].second;
    if (const IndexedVoxel* now = index_.find(c.before.key())) {
      c.after = *now;
      c.has_after = true;
    }
    if (c.had_before || c.has_after) changes.push_back(c);
  }
  before_.clear();
  out.assign(std::move(changes));
  // The faces of each changed column, once: the estimates whose footprints hold it compare
  // heights instead of reading it again.
  out.findColumnFaces([this](int kx, int ky, std::vector<ColumnFace>& faces) {
    estimator_.columnFaces(index_, kx, ky, faces);
  });
  return out;
}

void TraversabilityMap::forgetFootprints() {
  footprints_.clear();
  before_.clear();
}

void TraversabilityMap::setFoldChanges(bool on) {
  fold_on_ = on;
  if (!on) forgetFootprints();
}

TraversabilityMap::FoldStats TraversabilityMap::foldStats() const {
  FoldStats s;
  s.kept = footprints_.size();
  s.bytes = footprints_.memoryBytes();
  s.folded = last_folded_;
  s.folded_grown = last_folded_grown_;
  s.gathered = last_gathered_;
  return s;
}

std::size_t TraversabilityMap::recomputeAll() {
  last_changed_.clear();
  pending_.clear();
  pending_depth_.clear();
  pending_scans_ = 0;
  rebuildIndex();
  std::vector<const IndexedVoxel*> all;
  all.reserve(index_.size());
  index_.forEach([&](const IndexedVoxel& v) { all.push_back(&v); });
  std::vector<VoxelEstimate> results(all.size());
  parallelForBalanced(all.size(), threads_,
                      [&](std::size_t i) { results[i] = estimator_.estimate(index_, *all[i]); });
  TreePathCursor nodes(*tree_);
  for (std::size_t i = 0; i < all.size(); ++i) {
    IndexedVoxel* v = const_cast<IndexedVoxel*>(all[i]);
    if (writeEstimate(v, results[i], nodes)) last_changed_.push_back(v->key());
  }
  ++revision_;
  return all.size();
}

Result<ScanInsertStats> TraversabilityMap::insertScan(const octomap::Pointcloud& points_sensor,
                                                      const octomap::pose6d& T_W_S) {
  const auto& q = T_W_S.rot();
  const auto& tr = T_W_S.trans();
  const double qn = std::sqrt(q.u() * q.u() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  if (!std::isfinite(qn) || std::abs(qn - 1.0) > 1e-3) {
    return Status::invalid("TraversabilityMap::insertScan: sensor pose quaternion has norm " +
                           std::to_string(qn) + ", expected a unit quaternion");
  }
  if (!std::isfinite(tr.x()) || !std::isfinite(tr.y()) || !std::isfinite(tr.z())) {
    return Status::invalid("TraversabilityMap::insertScan: sensor position is not finite");
  }
  // The rotation as a matrix, once: a fraction of a quaternion product per point (normalised:
  // a rigid rotation even for a quaternion a little off unit norm).
  const double w = q.u() / qn, x = q.x() / qn, y = q.y() / qn, z = q.z() / qn;
  const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  return insertPoints(ScanPoints{points_sensor, R, tr});
}

Result<ScanInsertStats> TraversabilityMap::insertScanWorld(const octomap::Pointcloud& points_world,
                                                           const octomap::point3d& origin) {
  return insertPoints(ScanPoints{points_world, nullptr, origin});
}

Result<ScanInsertStats> TraversabilityMap::insertPoints(const ScanPoints& scan) {
  const octomap::point3d& origin = scan.origin;
  ScanInsertStats st;
  st.points_in = scan.points.size();
  octomap::OcTreeKey origin_key;
  if (!std::isfinite(origin.x()) || !std::isfinite(origin.y()) || !std::isfinite(origin.z()) ||
      !tree_->coordToKeyChecked(origin, origin_key)) {
    return Status::outOfRange("TraversabilityMap::insertScan: sensor origin (" +
                              std::to_string(origin.x()) + ", " + std::to_string(origin.y()) +
                              ", " + std::to_string(origin.z()) +
                              ") is outside the octree's range");
  }
  const auto t0 = Clock::now();
  std::vector<octomap::OcTreeKey> changed;
  if (mode_ == InsertionMode::kExact) {
    const double max_range = params_.max_range_m;
    octomap::Pointcloud cloud;
    cloud.reserve(scan.points.size());
    octomap::point3d p;
    octomap::OcTreeKey k;
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
      if (!admitPoint(scan, i, *tree_, st, p, k)) continue;
      if ((p - origin).norm() > max_range) ++st.beyond_max_range;
      cloud.push_back(p);
    }
    st.points_used = cloud.size();
    insertRaysExact(cloud, origin, changed);
  } else {
    inserter_.insert(scan, params_.max_range_m, threads_, *tree_, index_, st, changed);
    for (const uint64_t code : inserter_.createdFree()) noteFree(keyOfMorton(code));
    for (const uint64_t code : inserter_.createdFree()) noteFirstSeen(keyOfMorton(code));
  }
  st.seconds_insert = secondsSince(t0);

  const auto t1 = Clock::now();
  last_changed_.clear();
  st.voxels_changed = changed.size();
  indexChanges(changed, mode_ == InsertionMode::kExact ? nullptr : &inserter_.changedLeaves());
  if (refresh_every_ > 0 && ++pending_scans_ >= refresh_every_) {
    st.voxels_recomputed = updatePending();
    st.recomputed_footprint = last_footprint_;
    st.recomputed_grown = last_grown_;
    st.traversability_updated = true;
  } else if (refresh_every_ == 0) {
    ++pending_scans_;
  }
  st.voxels_unchanged = last_unchanged_;
  st.seconds_traversability = secondsSince(t1);
  ++revision_;
  return st;
}

void TraversabilityMap::insertRaysExact(const octomap::Pointcloud& cloud,
                                        const octomap::point3d& origin,
                                        std::vector<octomap::OcTreeKey>& changed) {
  const double max_range = params_.max_range_m;
  // Rays as OctoMap's computeUpdate casts them (to the endpoint, or to max range without an
  // endpoint), with one difference: a ray that passes over a voxel's measured surface
  // (passesOver) is no evidence against it.
  octomap::KeySet free_cells, occupied_cells;
  // OctoMap's updateNode writes leaves and prunes on its own: no promise of the mask holds.
  inserter_.onExternalWrite(TreeWrite::anywhere());
  // Each hit's height samples, in cloud order, for its leaf right after its update (below).
  std::unordered_map<octomap::OcTreeKey, std::vector<float>, octomap::OcTreeKey::KeyHash> samples;
  octomap::KeyRay ray;
  const double res = tree_->getResolution();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const octomap::point3d& p = cloud[i];
    octomap::point3d end = p;
    const bool hit = (p - origin).norm() <= max_range;
    if (hit) {
      octomap::OcTreeKey key;
      if (tree_->coordToKeyChecked(p, key)) {
        occupied_cells.insert(key);
        samples[key].push_back(p.z());
      }
    } else {
      end = origin + (p - origin).normalized() * static_cast<float>(max_range);
    }
    if (!tree_->computeRayKeys(origin, end, ray)) continue;
    const octomap::point3d dir = end - origin;
    const double len2 = dir.dot(dir);
    for (const octomap::OcTreeKey& key : ray) {
      const IndexedVoxel* v = index_.find(key);
      if (v && v->n > 0 && len2 > 0) {
        const octomap::point3d c = tree_->keyToCoord(key);
        const double t = std::clamp((c - origin).dot(dir) / len2, 0.0, 1.0);
        const double z_ray = origin.z() + t * dir.z();
        if (passesOver(z_ray, v->z, res)) continue;
      }
      free_cells.insert(key);
    }
  }
  for (const auto& key : occupied_cells) free_cells.erase(key);

  std::vector<octomap::OcTreeKey> first_seen;
  for (const auto& key : free_cells) {
    // The index holds exactly the occupied leaves: cheaper than a second tree descent.
    const bool was_occ = index_.contains(key);
    const bool unknown = !was_occ && tree_->search(key) == nullptr;
    const TravOcTreeNode* after = tree_->updateNode(key, false);
    if (was_occ && !(after && tree_->isNodeOccupied(after))) changed.push_back(key);
    if (after && !tree_->isNodeOccupied(after)) noteFree(key);
    if (unknown) first_seen.push_back(key);
  }
  // As the fast insertion does, once the tree holds all of the scan's free space.
  for (const auto& key : first_seen) noteFirstSeen(key);
  // Each hit gets its height samples right after its update: added after all the hits, they
  // could find eight voxels first hit in this scan already pruned into one coarse node (none had
  // a payload yet to keep them apart) and land on it, and a later expansion would copy them, and
  // the scores that followed, to all eight.
  const unsigned above_leaves = tree_->getTreeDepth() - 1;
  for (const auto& key : occupied_cells) {
    tree_->updateNode(key, true);
    // The voxel's own leaf: an update that pruned its group anyway (seven siblings with no
    // payload, from a map written before this rule) returns the coarse node, which must not
    // take the samples.
    TravOcTreeNode* node = tree_->search(key);
    if (node && node != tree_->search(key, above_leaves)) {
      for (const float z : samples[key]) node->addHeightSample(z, z > origin.z());
    }
    changed.push_back(key);
  }
}

Result<TouchStats> TraversabilityMap::applyTouches(const std::vector<TouchObservation>& contacts) {
  TouchStats st;
  std::vector<octomap::OcTreeKey> changed;
  const double res = tree_->getResolution();
  const int search_k = std::max(1, static_cast<int>(std::ceil(params_.step_critical_m / res)));
  for (const TouchObservation& c : contacts) {
    octomap::OcTreeKey key;
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z) ||
        !std::isfinite(c.stamp_s) || !tree_->coordToKeyChecked(c.x, c.y, c.z, key)) {
      ++st.refused;
      continue;
    }
    // The contact presses on the surface voxel nearest to it in its column (a few voxels up or
    // down: the pad sits on the top face), else the ground was never seen there: fill it in.
    const IndexedVoxel* best = nullptr;
    int best_d = std::numeric_limits<int>::max();
    index_.forEachInColumn(key[0], key[1], static_cast<int>(key[2]) - search_k,
                           static_cast<int>(key[2]) + search_k, [&](const IndexedVoxel& v) {
                             if (!v.surface()) return;
                             const int d = std::abs(static_cast<int>(v.kz) - key[2]);
                             if (d < best_d) {
                               best_d = d;
                               best = &v;
                             }
                           });
    if (best) {
      const octomap::OcTreeKey bk = best->key();
      if (!tree_->touch(bk, c.stamp_s)) continue;
      inserter_.onExternalWrite(TreeWrite::leaf(bk));
      ++st.touched;
      changed.push_back(bk);
      continue;
    }
    const TravOcTreeNode* existing = tree_->search(key);
    if (existing && tree_->isNodeOccupied(existing)) {
      // Occupied but not a surface (something directly on it): touch it all the same.
      tree_->touch(key, c.stamp_s);
      inserter_.onExternalWrite(TreeWrite::leaf(key));
      ++st.touched;
      changed.push_back(key);
      continue;
    }
    // A leaf made occupied (and maybe expanded out of a pruned node) outside a batch.
    inserter_.onExternalWrite(TreeWrite::leaf(key));
    TravOcTreeNode* node = tree_->setNodeValue(key, tree_->getClampingThresMaxLog());
    if (!node) {
      ++st.refused;
      continue;
    }
    node->setHeightStats(static_cast<float>(c.z), 0);
    node->setFlags(static_cast<uint8_t>(node->flags() | kFlagFilled));
    tree_->touch(key, c.stamp_s);
    ++st.filled;
    ++st.touched;
    changed.push_back(key);
  }
  last_changed_.clear();
  st.voxels_recomputed = refreshKeys(changed);
  ++revision_;
  return st;
}

std::array<double, 3> TraversabilityMap::voxelCentre(const octomap::OcTreeKey& key) const {
  return {tree_->keyToCoord(key[0]), tree_->keyToCoord(key[1]), tree_->keyToCoord(key[2])};
}

VoxelAnswer TraversabilityMap::answerFrom(const IndexedVoxel& v) const {
  VoxelAnswer a;
  a.found = true;
  a.key = v.key();
  const std::array<double, 3> c = voxelCentre(a.key);
  a.x = c[0];
  a.y = c[1];
  a.z = c[2];
  a.t = static_cast<float>(TravOcTreeNode::dequantiseScore(v.t_q));
  a.sigma2 = v.sigma2;
  a.state = estimator_.state(a.t, a.sigma2);
  a.flags = static_cast<uint8_t>(v.flags & kAnswerFlags);
  a.touch_count = v.touches;
  return a;
}

VoxelAnswer TraversabilityMap::answerAt(const octomap::OcTreeKey& key) const {
  const IndexedVoxel* v = index_.find(key);
  if (v != nullptr && v->surface()) return answerFrom(*v);
  VoxelAnswer a;
  a.key = key;
  const std::array<double, 3> c = voxelCentre(key);
  a.x = c[0];
  a.y = c[1];
  a.z = c[2];
  return a;
}

const IndexedVoxel* TraversabilityMap::surfaceNear(const octomap::OcTreeKey& key, double z) const {
  const double res = tree_->getResolution();
  const double clearance = params_.clearance_height_m;
  const int lo = static_cast<int>(std::floor((z - clearance) / res)) - 1;
  const int hi = static_cast<int>(std::ceil((z + clearance) / res)) + 1;
  const IndexedVoxel* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  index_.forEachInColumn(key[0], key[1], std::max(0, lo + 32768),
                         std::min(65535, hi + 32768),  // keys: floor(z / res) + 2^15
                         [&](const IndexedVoxel& v) {
                           if (!v.surface()) return;
                           const double d = std::abs(tree_->keyToCoord(v.kz) - z);
                           if (d <= clearance + 1e-9 && d < best_d) {
                             best_d = d;
                             best = &v;
                           }
                         });
  return best;
}

VoxelAnswer TraversabilityMap::query(double x, double y, double z) const {
  VoxelAnswer a;
  a.x = x;
  a.y = y;
  a.z = z;
  octomap::OcTreeKey key;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) ||
      !tree_->coordToKeyChecked(x, y, z, key)) {
    return a;
  }
  if (const IndexedVoxel* best = surfaceNear(key, z)) return answerFrom(*best);
  // No voxel in this column near z: between two LiDAR rings, predict from the ones around.
  const VoxelAnswer inferred = predict(key, z);
  return inferred.found ? inferred : a;
}

void TraversabilityMap::setPredictionMemo(bool on) {
  memo_on_ = on;
  if (!on) memo_->clear();
}

VoxelAnswer TraversabilityMap::fromPrediction(const octomap::OcTreeKey& column,
                                              const PredictionMemo::Prediction& p) const {
  VoxelAnswer a;
  if (!p.found) return a;
  a.found = true;
  a.key = octomap::OcTreeKey(column[0], column[1], p.kz);
  const std::array<double, 3> c = voxelCentre(a.key);
  a.x = c[0];
  a.y = c[1];
  a.z = c[2];
  a.t = p.t;
  a.sigma2 = p.sigma2;
  a.state = estimator_.state(a.t, a.sigma2);
  a.flags = kFlagInferred;
  return a;
}

namespace {
PredictionMemo::Prediction predictionOf(const VoxelAnswer& a) {
  PredictionMemo::Prediction p;
  p.found = a.found;
  if (a.found) {
    p.kz = a.key[2];
    p.t = a.t;
    p.sigma2 = a.sigma2;
  }
  return p;
}
}  // namespace

VoxelAnswer TraversabilityMap::predict(const octomap::OcTreeKey& key, double z) const {
  const PredictionMemo::Query q{key[0], key[1], z};
  PredictionMemo::Prediction p;
  if (memo_on_ && memo_->find(q, p)) return fromPrediction(key, p);
  p = predictionOf(estimator_.infer(index_, key, z, tree_->getResolution()));
  if (memo_on_) memo_->insert(q, p);
  return fromPrediction(key, p);
}

std::vector<VoxelAnswer> TraversabilityMap::queryPoints(
    const std::vector<std::array<double, 3>>& points) const {
  std::vector<VoxelAnswer> out(points.size());
  const double res = tree_->getResolution();
  struct Item {
    uint32_t cell;
    uint32_t i;
    octomap::OcTreeKey key;
  };
  std::vector<Item> items;
  items.reserve(points.size());
  std::vector<const Item*> pending;  // no voxel near z in the column: predicted below
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    VoxelAnswer& a = out[i];
    a.x = p[0];
    a.y = p[1];
    a.z = p[2];
    octomap::OcTreeKey key;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) ||
        !tree_->coordToKeyChecked(p[0], p[1], p[2], key)) {
      continue;
    }
    items.push_back({VoxelIndex::cellOf(key[0], key[1]), static_cast<uint32_t>(i), key});
  }
  // Each point's own column first, as query() reads it (bottom up, the first of equally near
  // voxels wins): a column is a few loads, so points that share a cell gain nothing from
  // reading the cell once (which, for points spread over a site, reads 64 columns for one).
  for (const Item& it : items) {
    if (const IndexedVoxel* best = surfaceNear(it.key, points[it.i][2])) {
      out[it.i] = answerFrom(*best);
    } else {
      pending.push_back(&it);
    }
  }
  if (pending.empty()) return out;
  // What the memo holds is answered from it; the rest is predicted below and kept.
  if (memo_on_) {
    std::vector<PredictionMemo::Query> queries;
    queries.reserve(pending.size());
    for (const Item* it : pending) queries.push_back({it->key[0], it->key[1], points[it->i][2]});
    std::vector<PredictionMemo::Prediction> kept;
    std::vector<uint8_t> hit;
    memo_->findAll(queries, kept, hit);
    std::size_t n = 0;
    for (std::size_t j = 0; j < pending.size(); ++j) {
      if (!hit[j]) {
        pending[n++] = pending[j];
        continue;
      }
      const Item& it = *pending[j];
      if (kept[j].found) out[it.i] = fromPrediction(it.key, kept[j]);
    }
    pending.resize(n);
    if (pending.empty()) return out;
  }
  // Predictions at one height next to each other, then by cell: neighbours share the cells read.
  std::sort(pending.begin(), pending.end(), [&](const Item* a, const Item* b) {
    const double za = points[a->i][2], zb = points[b->i][2];
    if (za != zb) return za < zb;
    if (a->cell != b->cell) return a->cell < b->cell;
    if (a->key[1] != b->key[1]) return a->key[1] < b->key[1];
    return a->key[0] != b->key[0] ? a->key[0] < b->key[0] : a->i < b->i;
  });
  // Points of one column at one height (a planner's lattice finer than the voxels, a path
  // sampled densely) share one prediction: the same column and the same bits of z.
  const auto sameQuery = [&](const Item* a, const Item* b) {
    return a->key[0] == b->key[0] && a->key[1] == b->key[1] &&
           std::memcmp(&points[a->i][2], &points[b->i][2], sizeof(double)) == 0;
  };
  std::vector<const Item*> unique;
  std::vector<uint32_t> owner(pending.size());
  unique.reserve(pending.size());
  for (std::size_t j = 0; j < pending.size(); ++j) {
    if (unique.empty() || !sameQuery(unique.back(), pending[j])) unique.push_back(pending[j]);
    owner[j] = static_cast<uint32_t>(unique.size() - 1);
  }
  const unsigned shares = unique.size() >= 256 ? query_threads_ : 1u;
  // The cache's tables cost more than a few predictions save: small batches go without.
  const bool cache = unique.size() >= 32;
  // A prediction costs from a few bounds tests (nothing around it: most points off the map) to a
  // gather of the whole 3.2 m disc, and such points lie together: each thread takes runs of
  // kPredictionGrain from a shared counter as it finishes (fixed halves left one thread idle
  // while the other did most of the work). Each answer goes to its own slot, so the result does
  // not depend on the schedule.
  constexpr std::size_t kPredictionGrain = 32;
  std::vector<PredictionMemo::Prediction> made(unique.size());
  parallelForBalancedWith(
      unique.size(), shares,
      [&] { return ColumnInference(estimator_, index_, params_.resolution_m, cache); },
      [&](ColumnInference& inference, std::size_t u) {
        const Item& it = *unique[u];
        made[u] = predictionOf(inference.infer(it.key, points[it.i][2], res));
      },
      kPredictionGrain, 1);
  for (std::size_t j = 0; j < pending.size(); ++j) {
    const PredictionMemo::Prediction& p = made[owner[j]];
    if (p.found) out[pending[j]->i] = fromPrediction(pending[j]->key, p);
  }
  if (memo_on_) {
    std::vector<PredictionMemo::Query> queries;
    queries.reserve(unique.size());
    for (const Item* it : unique) queries.push_back({it->key[0], it->key[1], points[it->i][2]});
    memo_->insertAll(queries, made);
  }
  return out;
}

Result<VoxelAnswer> TraversabilityMap::queryChecked(double x, double y, double z) const {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    return Status::invalid("query: point (" + std::to_string(x) + ", " + std::to_string(y) + ", " +
                           std::to_string(z) + ") is not finite");
  }
  octomap::OcTreeKey key;
  if (!tree_->coordToKeyChecked(x, y, z, key)) {
    return Status::outOfRange("query: point (" + std::to_string(x) + ", " + std::to_string(y) +
                              ", " + std::to_string(z) + ") is outside the octree's range");
  }
  return query(x, y, z);
}

std::vector<VoxelAnswer> TraversabilityMap::column(double x, double y) const {
  std::vector<VoxelAnswer> out;
  octomap::OcTreeKey key;
  if (!std::isfinite(x) || !std::isfinite(y) || !tree_->coordToKeyChecked(x, y, 0.0, key)) {
    return out;
  }
  index_.forEachInColumn(key[0], key[1], 0, 65535, [&](const IndexedVoxel& v) {
    if (v.surface()) out.push_back(answerFrom(v));
  });
  return out;
}

std::vector<VoxelAnswer> TraversabilityMap::box(const octomap::point3d& lo,
                                                const octomap::point3d& hi) const {
  std::vector<VoxelAnswer> out;
  octomap::OcTreeKey klo, khi;
  const octomap::point3d a(std::min(lo.x(), hi.x()), std::min(lo.y(), hi.y()),
                           std::min(lo.z(), hi.z()));
  const octomap::point3d b(std::max(lo.x(), hi.x()), std::max(lo.y(), hi.y()),
                           std::max(lo.z(), hi.z()));
  if (!tree_->coordToKeyChecked(a, klo) || !tree_->coordToKeyChecked(b, khi)) return out;
  const int cx0 = klo[0] >> VoxelIndex::kCellBits, cx1 = khi[0] >> VoxelIndex::kCellBits;
  const int cy0 = klo[1] >> VoxelIndex::kCellBits, cy1 = khi[1] >> VoxelIndex::kCellBits;
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx)
      index_.forEachInCell(cx, cy, klo[2], khi[2], [&](const IndexedVoxel& v) {
        if (!v.surface() || v.kx < klo[0] || v.kx > khi[0] || v.ky < klo[1] || v.ky > khi[1])
          return;
        const octomap::point3d c = tree_->keyToCoord(v.key());
        if (c.x() < a.x() || c.y() < a.y() || c.z() < a.z() || c.x() > b.x() || c.y() > b.y() ||
            c.z() > b.z())
          return;  // the box holds voxels by their centre
        out.push_back(answerFrom(v));
      });
  std::sort(out.begin(), out.end(), [](const VoxelAnswer& p, const VoxelAnswer& q) {
    if (p.key[2] != q.key[2]) return p.key[2] < q.key[2];
    if (p.key[1] != q.key[1]) return p.key[1] < q.key[1];
    return p.key[0] < q.key[0];
  });
  return out;
}

Grid2D TraversabilityMap::project(double height) const {
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = -1, y1 = -1;
  index_.forEach([&](const IndexedVoxel& v) {
    if (!v.surface()) return;
    x0 = std::min<int>(x0, v.kx);
    y0 = std::min<int>(y0, v.ky);
    x1 = std::max<int>(x1, v.kx);
    y1 = std::max<int>(y1, v.ky);
  });
  if (x1 < 0) {
    Grid2D g;
    g.height = height;
    g.resolution = tree_->getResolution();
    return g;
  }
  const double res = tree_->getResolution();
  const double half = 0.5 * res;
  return project(height, tree_->keyToCoord(static_cast<octomap::key_type>(x0)) - half + 1e-6,
                 tree_->keyToCoord(static_cast<octomap::key_type>(y0)) - half + 1e-6,
                 tree_->keyToCoord(static_cast<octomap::key_type>(x1)) + half - 1e-6,
                 tree_->keyToCoord(static_cast<octomap::key_type>(y1)) + half - 1e-6);
}

Grid2D TraversabilityMap::project(double height, double x0, double y0, double x1, double y1) const {
  Grid2D g;
  g.height = height;
  const double res = tree_->getResolution();
  g.resolution = res;
  octomap::OcTreeKey k0, k1;
  if (!tree_->coordToKeyChecked(std::min(x0, x1), std::min(y0, y1), height, k0) ||
      !tree_->coordToKeyChecked(std::max(x0, x1), std::max(y0, y1), height, k1)) {
    return g;
  }
  g.width = static_cast<uint32_t>(k1[0] - k0[0] + 1);
  g.rows = static_cast<uint32_t>(k1[1] - k0[1] + 1);
  g.origin_x = tree_->keyToCoord(k0[0]) - 0.5 * res;
  g.origin_y = tree_->keyToCoord(k0[1]) - 0.5 * res;
  const std::size_t n = static_cast<std::size_t>(g.width) * g.rows;
  g.data.assign(n, -1);
  g.state.assign(n, static_cast<int8_t>(TravState::kUnknown));
  g.t.assign(n, std::numeric_limits<float>::quiet_NaN());
  std::vector<float> best(n, std::numeric_limits<float>::infinity());
  const double clearance = params_.clearance_height_m;
  const int cx0 = k0[0] >> VoxelIndex::kCellBits, cx1 = k1[0] >> VoxelIndex::kCellBits;
  const int cy0 = k0[1] >> VoxelIndex::kCellBits, cy1 = k1[1] >> VoxelIndex::kCellBits;
  const int kz_lo = std::max(0, static_cast<int>(tree_->coordToKey(height - clearance)) - 1);
  const int kz_hi = std::min(65535, static_cast<int>(tree_->coordToKey(height + clearance)) + 1);
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      index_.forEachInCell(cx, cy, kz_lo, kz_hi, [&](const IndexedVoxel& v) {
        if (!v.surface() || v.kx < k0[0] || v.kx > k1[0] || v.ky < k0[1] || v.ky > k1[1]) return;
        const double d = std::abs(tree_->keyToCoord(v.kz) - height);
        if (d > clearance + 1e-9) return;
        const std::size_t i = static_cast<std::size_t>(v.ky - k0[1]) * g.width + (v.kx - k0[0]);
        if (d >= best[i]) return;
        best[i] = static_cast<float>(d);
        const VoxelAnswer a = answerFrom(v);
        g.state[i] = static_cast<int8_t>(a.state);
        g.t[i] = a.t;
        g.data[i] = a.state == TravState::kUnknown
                        ? int8_t{-1}
                        : static_cast<int8_t>(std::lround(100.0 * std::clamp(a.t, 0.f, 1.f)));
      });
    }
  }
  return g;
}

CellState TraversabilityMap::cellState(const TravOcTreeNode& node) const {
  const double p = node.getOccupancy();
  const float s2 = node.sigma2();
  if (!std::isnan(s2) && s2 >= params_.sigma2_threshold) return CellState::kUnknown;
  if (p <= params_.m_free) return CellState::kFree;
  if (p >= params_.m_occ) return CellState::kOccupied;
  return CellState::kUnknown;
}

MapCounts TraversabilityMap::counts() const {
  MapCounts c;
  c.memory_bytes = tree_->memoryUsage();
  c.inner_nodes =
      tree_->size() >= tree_->getNumLeafNodes() ? tree_->size() - tree_->getNumLeafNodes() : 0;
  bool any = false;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    ++c.leaf_nodes;
    switch (cellState(*it)) {
      case CellState::kFree:
        ++c.free_voxels;
        break;
      case CellState::kOccupied:
        ++c.occupied_voxels;
        break;
      default:
        ++c.unknown_voxels;
    }
    const double half = 0.5 * it.getSize();
    const octomap::point3d p = it.getCoordinate();
    const double lo[3] = {p.x() - half, p.y() - half, p.z() - half};
    const double hi[3] = {p.x() + half, p.y() + half, p.z() + half};
    for (int i = 0; i < 3; ++i) {
      c.min[i] = any ? std::min(c.min[i], lo[i]) : lo[i];
      c.max[i] = any ? std::max(c.max[i], hi[i]) : hi[i];
    }
    any = true;
  }
  index_.forEach([&](const IndexedVoxel& v) {
    if (v.flags & kFlagTouched) ++c.touched;
    if (!v.surface()) return;
    ++c.surface_voxels;
    const VoxelAnswer a = answerFrom(v);
    if (a.state == TravState::kTraversable) {
      ++c.traversable;
    } else if (a.state == TravState::kNonTraversable) {
      ++c.non_traversable;
    } else {
      ++c.unknown_surface;
    }
  });
  return c;
}

VoxelEstimate TraversabilityMap::explain(const octomap::OcTreeKey& key) const {
  const IndexedVoxel* v = index_.find(key);
  if (!v) return VoxelEstimate{};
  return estimator_.estimate(index_, *v);
}

}  // namespace octotrav
