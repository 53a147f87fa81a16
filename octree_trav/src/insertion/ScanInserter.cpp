#include "octree_trav/insertion/ScanInserter.h"

#include <algorithm>

#include "FastInsertScratch.h"
#include "octree_trav/MortonKey.h"
#include "octree_trav/MortonSort.h"
#include "octree_trav/ParallelFor.h"
#include "octree_trav/TravOcTree.h"
#include "octree_trav/VoxelIndex.h"

namespace octotrav {

ScanInserter::ScanInserter(double resolution)
    : scratch_(std::make_unique<FastInsertScratch>(resolution)) {}
ScanInserter::~ScanInserter() = default;
ScanInserter::ScanInserter(ScanInserter&&) noexcept = default;
ScanInserter& ScanInserter::operator=(ScanInserter&&) noexcept = default;

const std::vector<TravOcTreeNode>& ScanInserter::changedLeaves() const {
  return scratch_->changed_leaves;
}

const std::vector<uint64_t>& ScanInserter::createdFree() const { return scratch_->created_free; }

void ScanInserter::onExternalWrite(const TreeWrite& write) {
  if (write.one_leaf) {
    clamped_free_.unsetSiblings(mortonOf(write.key));
  } else {
    clamped_free_.clear();
  }
}

void ScanInserter::insert(const ScanPoints& scan, double max_range, unsigned threads,
                          TravOcTree& tree, const VoxelIndex& index, ScanInsertStats& st,
                          std::vector<octomap::OcTreeKey>& changed) {
  const auto box = collectEndpoints(scan, max_range, threads, tree, st);
  const double cost = planRays(scan.origin);
  castRays(scan.origin, box, cost, threads, index);
  applyBatch(scan.origin, threads, tree, st, changed);
}

std::array<octomap::OcTreeKey, 2> ScanInserter::collectEndpoints(const ScanPoints& scan,
                                                                 double max_range, unsigned threads,
                                                                 const TravOcTree& tree,
                                                                 ScanInsertStats& st) {
  FastInsertScratch& s = *scratch_;
  const octomap::point3d& origin = scan.origin;
  // Endpoints by voxel (Morton order, then point order): each occupied voxel is hit once and
  // keeps every height sample, and one ray per voxel stands for the rays that end in it. The
  // points are checked, moved to the map frame and keyed by the threads, each a contiguous
  // share into lists of its own: joined in share order, the lists are in point order.
  const std::size_t n_points = scan.points.size();
  constexpr std::size_t kMinPointsPerShare = 4096;
  const std::size_t shares =
      std::max<std::size_t>(1, std::min<std::size_t>(threads, n_points / kMinPointsPerShare));
  if (s.world.size() < n_points) s.world.resize(n_points);
  s.share_hits.resize(shares);
  s.share_far_ends.resize(shares);
  std::vector<ScanInsertStats> share_st(shares);
  std::vector<std::array<octomap::OcTreeKey, 2>> share_box(shares);
  parallelFor(
      shares, static_cast<unsigned>(shares),
      [&](std::size_t t) {
        auto& hits = t == 0 ? s.hits : s.share_hits[t];
        auto& far_ends = t == 0 ? s.far_ends : s.share_far_ends[t];
        hits.clear();
        far_ends.clear();
        ScanInsertStats c;  // on the stack: the threads' counts would share cache lines
        octomap::OcTreeKey key, lo, hi;
        tree.coordToKeyChecked(origin, key);
        lo = hi = key;
        octomap::point3d p;
        const std::size_t a = n_points * t / shares, b = n_points * (t + 1) / shares;
        for (std::size_t i = a; i < b; ++i) {
          if (!admitPoint(scan, i, tree, c, p, key)) continue;
          ++c.points_used;
          if ((p - origin).norm() <= max_range) {
            s.world[i] = p;
            hits.emplace_back(mortonOf(key), static_cast<uint32_t>(i));
          } else {
            ++c.beyond_max_range;
            const octomap::point3d end =
                origin + (p - origin).normalized() * static_cast<float>(max_range);
            if (!tree.coordToKeyChecked(end, key)) continue;
            s.world[i] = end;
            far_ends.emplace_back(mortonOf(key), static_cast<uint32_t>(i));
          }
          for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], key[k]);
            hi[k] = std::max(hi[k], key[k]);
          }
        }
        share_st[t] = c;
        share_box[t] = {lo, hi};
      },
      1);
  octomap::OcTreeKey lo = share_box[0][0], hi = share_box[0][1];
  for (std::size_t t = 0; t < shares; ++t) {
    const ScanInsertStats& c = share_st[t];
    st.dropped_nonfinite += c.dropped_nonfinite;
    st.dropped_no_return += c.dropped_no_return;
    st.refused_out_of_range += c.refused_out_of_range;
    st.beyond_max_range += c.beyond_max_range;
    st.points_used += c.points_used;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], share_box[t][0][k]);
      hi[k] = std::max(hi[k], share_box[t][1][k]);
    }
    if (t == 0) continue;
    s.hits.insert(s.hits.end(), s.share_hits[t].begin(), s.share_hits[t].end());
    s.far_ends.insert(s.far_ends.end(), s.share_far_ends[t].begin(), s.share_far_ends[t].end());
  }
  sortByMorton(s.hits, s.sort_tmp);
  sortByMorton(s.far_ends, s.sort_tmp);
  return {lo, hi};
}

double ScanInserter::planRays(const octomap::point3d& origin) {
  FastInsertScratch& s = *scratch_;
  const auto& hits = s.hits;
  const auto& far_ends = s.far_ends;
  // The rays to cast, with the running sum of their lengths to share them out.
  s.hit_updates.clear();
  s.heights.clear();
  s.ray_ends.clear();
  s.ray_cost.clear();
  double cost = 0.0;
  const auto addRay = [&](const octomap::point3d& end) {
    s.ray_ends.push_back(end);
    cost += (end - origin).norm();
    s.ray_cost.push_back(cost);
  };
  for (std::size_t i = 0; i < hits.size();) {
    std::size_t j = i;
    KeyUpdate u;
    u.morton = hits[i].first;
    u.key = keyOfMorton(u.morton);
    u.hit = true;
    u.sample_begin = static_cast<uint32_t>(s.heights.size());
    for (; j < hits.size() && hits[j].first == hits[i].first; ++j) {
      s.heights.push_back(s.world[hits[j].second].z());
    }
    u.sample_count = static_cast<uint32_t>(j - i);
    addRay(s.world[hits[i].second]);
    s.hit_updates.push_back(u);
    i = j;
  }
  for (std::size_t i = 0; i < far_ends.size(); ++i) {
    if (i > 0 && far_ends[i].first == far_ends[i - 1].first) continue;
    addRay(s.world[far_ends[i].second]);
  }
  return cost;
}

void ScanInserter::castRays(const octomap::point3d& origin,
                            const std::array<octomap::OcTreeKey, 2>& box, double cost,
                            unsigned threads, const VoxelIndex& index) {
  FastInsertScratch& s = *scratch_;
  const auto& ray_ends = s.ray_ends;
  const auto& ray_cost = s.ray_cost;
  // The measured surfaces of a block of keys: its index cells' voxels in its kz range. Read
  // from the casting threads: the index is not written while they run.
  const SurfaceSource surfaces = [&index](const octomap::OcTreeKey& b_lo,
                                          const octomap::OcTreeKey& b_hi,
                                          std::vector<SurfaceVoxel>& out) {
    const int cb = VoxelIndex::kCellBits;
    for (int cy = b_lo[1] >> cb; cy <= (b_hi[1] >> cb); ++cy) {
      for (int cx = b_lo[0] >> cb; cx <= (b_hi[0] >> cb); ++cx) {
        index.forEachInCell(cx, cy, b_lo[2], b_hi[2], [&](const IndexedVoxel& v) {
          if (v.n > 0 && v.kx >= b_lo[0] && v.kx <= b_hi[0] && v.ky >= b_lo[1] && v.ky <= b_hi[1]) {
            out.push_back(SurfaceVoxel{v.key(), v.z});
          }
        });
      }
    }
  };
  // Rays in Morton order of their end, cut into shares of equal total length: each thread
  // casts its share into a caster of its own; freeing is an OR, so the merged bitmap is the
  // one a single caster would give.
  constexpr std::size_t kMinRaysPerThread = 256;
  const std::size_t n_threads =
      std::max<std::size_t>(1, std::min<std::size_t>(threads, ray_ends.size() / kMinRaysPerThread));
  s.reserveCasters(n_threads);
  std::vector<std::size_t> share(n_threads + 1, ray_ends.size());
  share[0] = 0;
  for (std::size_t t = 1; t < n_threads; ++t) {
    const double target = cost * double(t) / double(n_threads);
    share[t] = static_cast<std::size_t>(std::lower_bound(ray_cost.begin(), ray_cost.end(), target) -
                                        ray_cost.begin());
  }
  parallelFor(
      n_threads, static_cast<unsigned>(n_threads),
      [&](std::size_t t) {
        FreeSpaceCaster& caster = *s.casters[t];
        caster.begin(box[0], box[1], surfaces);
        for (std::size_t i = share[t]; i < share[t + 1]; ++i) caster.cast(origin, ray_ends[i]);
      },
      1);
  FreeSpaceCaster& caster = *s.casters[0];
  for (std::size_t t = 1; t < n_threads; ++t) caster.mergeFrom(*s.casters[t]);
}

void ScanInserter::applyBatch(const octomap::point3d& origin, unsigned threads, TravOcTree& tree,
                              ScanInsertStats& st, std::vector<octomap::OcTreeKey>& changed) {
  FastInsertScratch& s = *scratch_;
  FreeSpaceCaster& caster = *s.casters[0];
  // One sorted batch, the misses merged in as they are collected: a voxel hit in this scan is
  // not freed by it (occupied wins).
  s.changed_leaves.clear();
  s.clamped.clear();
  // Misses into leaves an earlier batch left clamped free would change nothing (most of the
  // voxels a scan frees): left out. A voxel hit now is unmarked first
  // (it is not freed by this batch, and will not be clamped free after it).
  for (const KeyUpdate& h : s.hit_updates) clamped_free_.unset(h.morton);
  st.misses_left_out = caster.dropMarked(clamped_free_);
  const std::size_t n = caster.collectInto(s.hit_updates, s.batch, threads);
  st.voxels_freed = n - s.hit_updates.size() + st.misses_left_out;
  s.created_free.clear();
  tree.applyKeyUpdates(s.batch.data(), s.batch.data() + n, s.heights,
                       static_cast<float>(origin.z()), changed, threads, &s.changed_leaves,
                       &s.clamped, &s.created_free);
  for (const uint64_t code : s.clamped) clamped_free_.set(code);
}

}  // namespace octotrav
