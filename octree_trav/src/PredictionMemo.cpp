#include "octree_trav/PredictionMemo.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "octree_trav/ColumnInference.h"
#include "octree_trav/VoxelIndex.h"

namespace octotrav {

PredictionMemo::PredictionMemo(double reach_vox, double resolution, double clearance_m)
    : reach_blocks_(static_cast<int>(std::ceil(std::max(0.0, reach_vox) / (1 << kBlockBits)))),
      reach_d2_(VoxelIndex::discD2(std::max(0.0, reach_vox))),
      resolution_(resolution),
      clearance_m_(clearance_m) {}

PredictionMemo::InBlock PredictionMemo::inBlock(const Query& q) {
  constexpr int kMask = (1 << kBlockBits) - 1;
  InBlock k;
  k.column = static_cast<uint8_t>(((q.ky & kMask) << kBlockBits) | (q.kx & kMask));
  // By the bits of the height: a prediction depends on the height given, not a rounding of it.
  std::memcpy(&k.z_bits, &q.z, sizeof k.z_bits);
  return k;
}

bool PredictionMemo::findLocked(const Query& q, Prediction& out) const {
  const auto b = blocks_.find(blockOf(q.kx, q.ky));
  if (b != blocks_.end()) {
    const auto e = b->second.entries.find(inBlock(q));
    if (e != b->second.entries.end()) {
      out = e->second;
      ++hits_;
      return true;
    }
  }
  ++misses_;
  return false;
}

void PredictionMemo::insertLocked(const Query& q, const Prediction& p) {
  if (entries_ >= kMaxEntries) {
    blocks_.clear();
    entries_ = 0;
  }
  Block& b = blocks_[blockOf(q.kx, q.ky)];
  if (b.entries.insert_or_assign(inBlock(q), p).second) ++entries_;
  const std::pair<int, int> levels = ColumnInference::readLevels(q.z, resolution_, clearance_m_);
  b.kz_lo = std::min(b.kz_lo, levels.first);
  b.kz_hi = std::max(b.kz_hi, levels.second);
}

void PredictionMemo::findAll(const std::vector<Query>& queries, std::vector<Prediction>& out,
                             std::vector<uint8_t>& hit) const {
  out.assign(queries.size(), Prediction{});
  hit.assign(queries.size(), 0);
  std::lock_guard<std::mutex> lock(mutex_);
  if (blocks_.empty()) {
    misses_ += queries.size();
    return;
  }
  for (std::size_t i = 0; i < queries.size(); ++i) hit[i] = findLocked(queries[i], out[i]);
}

bool PredictionMemo::find(const Query& q, Prediction& out) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return findLocked(q, out);
}

void PredictionMemo::insertAll(const std::vector<Query>& queries,
                               const std::vector<Prediction>& predictions) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t n = std::min(queries.size(), predictions.size());
  for (std::size_t i = 0; i < n; ++i) insertLocked(queries[i], predictions[i]);
}

void PredictionMemo::insert(const Query& q, const Prediction& p) {
  std::lock_guard<std::mutex> lock(mutex_);
  insertLocked(q, p);
}

bool PredictionMemo::reaches(const Source& s, uint32_t block, const Block& b) const {
  constexpr int kSide = 1 << kBlockBits;
  const int64_t bx0 = static_cast<int64_t>(block >> 16) * kSide;
  const int64_t by0 = static_cast<int64_t>(block & 0xFFFF) * kSide;
  const int64_t dx = std::max<int64_t>({0, bx0 - s.x1, s.x0 - (bx0 + kSide - 1)});
  const int64_t dy = std::max<int64_t>({0, by0 - s.y1, s.y0 - (by0 + kSide - 1)});
  if (dx * dx + dy * dy > reach_d2_) return false;
  // A change at kz is read at kz, and at kz - 1 through the surface bit of the voxel below.
  const auto it = std::lower_bound(s.levels.begin(), s.levels.end(), b.kz_lo);
  return it != s.levels.end() && *it <= b.kz_hi + 1;
}

void PredictionMemo::forgetAround(const octomap::OcTreeKey* first, const octomap::OcTreeKey* last) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (blocks_.empty() || first == last) return;
  // The changes by block: their columns' bounds and their levels.
  std::unordered_map<uint32_t, Source> sources;
  for (const octomap::OcTreeKey* k = first; k != last; ++k) {
    const int kx = (*k)[0], ky = (*k)[1];
    const auto in = sources.try_emplace(blockOf(kx, ky), Source{kx, kx, ky, ky, {}});
    Source& s = in.first->second;
    s.x0 = std::min(s.x0, kx);
    s.x1 = std::max(s.x1, kx);
    s.y0 = std::min(s.y0, ky);
    s.y1 = std::max(s.y1, ky);
    s.levels.push_back((*k)[2]);
  }
  for (auto& e : sources) {
    std::vector<int>& l = e.second.levels;
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  const int r = reach_blocks_;
  const std::size_t window = static_cast<std::size_t>(2 * r + 1) * (2 * r + 1);
  const auto drop = [&](std::unordered_map<uint32_t, Block>::iterator it) {
    forgotten_ += it->second.entries.size();
    entries_ -= it->second.entries.size();
    return blocks_.erase(it);
  };
  if (sources.size() * window <= blocks_.size()) {
    // Few changes against many kept blocks: the blocks around each change.
    for (const auto& e : sources) {
      const int bx = static_cast<int>(e.first >> 16), by = static_cast<int>(e.first & 0xFFFF);
      for (int y = std::max(0, by - r); y <= std::min(0xFFFF, by + r); ++y) {
        for (int x = std::max(0, bx - r); x <= std::min(0xFFFF, bx + r); ++x) {
          const auto it = blocks_.find((static_cast<uint32_t>(x) << 16) | static_cast<uint32_t>(y));
          if (it != blocks_.end() && reaches(e.second, it->first, it->second)) drop(it);
        }
      }
    }
    return;
  }
  // Otherwise each kept block asks whether a change may be read from it.
  for (auto it = blocks_.begin(); it != blocks_.end();) {
    const int bx = static_cast<int>(it->first >> 16), by = static_cast<int>(it->first & 0xFFFF);
    bool reached = false;
    for (int y = std::max(0, by - r); y <= std::min(0xFFFF, by + r) && !reached; ++y) {
      for (int x = std::max(0, bx - r); x <= std::min(0xFFFF, bx + r) && !reached; ++x) {
        const auto s = sources.find((static_cast<uint32_t>(x) << 16) | static_cast<uint32_t>(y));
        reached = s != sources.end() && reaches(s->second, it->first, it->second);
      }
    }
    it = reached ? drop(it) : std::next(it);
  }
}

void PredictionMemo::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  forgotten_ += entries_;
  blocks_.clear();
  entries_ = 0;
}

PredictionMemo::Stats PredictionMemo::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Stats s;
  s.entries = entries_;
  s.hits = hits_;
  s.misses = misses_;
  s.forgotten = forgotten_;
  return s;
}

}  // namespace octotrav
