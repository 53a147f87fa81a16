#include "octree_trav/PredictionMemo.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_set>

namespace octotrav {

PredictionMemo::PredictionMemo(double reach_vox)
    : reach_blocks_(static_cast<int>(std::ceil(std::max(0.0, reach_vox) / (1 << kBlockBits)))) {}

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
    const auto e = b->second.find(inBlock(q));
    if (e != b->second.end()) {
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
  if (blocks_[blockOf(q.kx, q.ky)].insert_or_assign(inBlock(q), p).second) ++entries_;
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

void PredictionMemo::forgetAround(const octomap::OcTreeKey* first, const octomap::OcTreeKey* last) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (blocks_.empty() || first == last) return;
  std::vector<uint32_t> sources;
  sources.reserve(static_cast<std::size_t>(last - first));
  for (const octomap::OcTreeKey* k = first; k != last; ++k) {
    sources.push_back(blockOf((*k)[0], (*k)[1]));
  }
  std::sort(sources.begin(), sources.end());
  sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
  const int r = reach_blocks_;
  const std::size_t window = static_cast<std::size_t>(2 * r + 1) * (2 * r + 1);
  const auto drop = [&](std::unordered_map<uint32_t, Block>::iterator it) {
    forgotten_ += it->second.size();
    entries_ -= it->second.size();
    return blocks_.erase(it);
  };
  if (sources.size() * window <= blocks_.size()) {
    // Few changes against many kept blocks: the blocks around each change.
    for (const uint32_t s : sources) {
      const int bx = static_cast<int>(s >> 16), by = static_cast<int>(s & 0xFFFF);
      for (int y = std::max(0, by - r); y <= std::min(0xFFFF, by + r); ++y) {
        for (int x = std::max(0, bx - r); x <= std::min(0xFFFF, bx + r); ++x) {
          const auto it = blocks_.find((static_cast<uint32_t>(x) << 16) | static_cast<uint32_t>(y));
          if (it != blocks_.end()) drop(it);
        }
      }
    }
    return;
  }
  // Otherwise each kept block asks whether a change lies within reach of it.
  const std::unordered_set<uint32_t> near(sources.begin(), sources.end());
  for (auto it = blocks_.begin(); it != blocks_.end();) {
    const int bx = static_cast<int>(it->first >> 16), by = static_cast<int>(it->first & 0xFFFF);
    bool reached = false;
    for (int y = std::max(0, by - r); y <= std::min(0xFFFF, by + r) && !reached; ++y) {
      for (int x = std::max(0, bx - r); x <= std::min(0xFFFF, bx + r) && !reached; ++x) {
        reached = near.count((static_cast<uint32_t>(x) << 16) | static_cast<uint32_t>(y)) != 0;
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
