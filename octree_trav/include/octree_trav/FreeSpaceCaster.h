#pragma once

#include <octomap/octomap_types.h>

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "octree_trav/KeyUpdate.h"
#include "octree_trav/MortonKey.h"

namespace octotrav {

/// Casts the free-space part of a scan's rays into a voxel bitmap of the scan's bounding box,
/// so that each voxel crossed by any number of rays costs one bit test per crossing and is
/// handed to the tree once. Blocks of B^3 voxels (B a power of two, aligned in key space) are
/// allocated as rays reach them; bits inside a block are in Morton order, so the freed voxels
/// come out already sorted for a batched tree update.
///
/// The pass-over rule of the exact insertion holds per crossing: a voxel holding a measured
/// surface (surface_z(key) finite) is freed only by a ray that crosses it below that surface
/// (z of the ray at the voxel centre below surface - resolution / 4).
class FreeSpaceCaster {
 public:
  /// @param key_to_coord_offset OctoMap's tree_max_val (32768 for 16-level trees)
  FreeSpaceCaster(double resolution, int key_to_coord_offset = 32768);

  /// Starts a scan whose rays stay within the keys [lo, hi] (inclusive, per axis).
  void begin(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi);

  /// Casts the ray from `origin` to `end` (end voxel excluded, as OctoMap's computeRayKeys).
  /// surface_z(const OcTreeKey&) -> float: measured surface height in the voxel, NaN if none.
  template <typename SurfaceZ>
  void cast(const octomap::point3d& origin, const octomap::point3d& end, SurfaceZ&& surface_z);

  /// Appends every freed voxel as a miss, in Morton order.
  void collect(std::vector<KeyUpdate>& out) const;

  std::size_t crossings() const { return crossings_; }

 private:
  struct Block {
    uint32_t bx, by, bz;
    std::size_t offset;  // of its words in words_: candidate bits, then freed bits
  };

  // Returns the block's words (candidate bits first), allocating it on first use.
  uint64_t* blockWords(uint32_t bx, uint32_t by, uint32_t bz);
  double coord(int key) const { return (double(key - offset_) + 0.5) * res_; }
  int keyOf(double c) const { return static_cast<int>(std::floor(c / res_)) + offset_; }

  double res_;
  int offset_;
  unsigned shift_ = 3;  // block edge B = 1 << shift_
  std::size_t words_per_bitset_ = 8;
  uint32_t lo_[3] = {0, 0, 0};
  uint32_t dims_[3] = {0, 0, 0};
  std::vector<uint32_t> table_;  // block number + 1 per block of the box, 0: none
  std::vector<Block> blocks_;
  std::vector<uint64_t> words_;
  std::unordered_map<uint64_t, float> surface_;  // candidate voxels: their surface height
  std::size_t crossings_ = 0;
};

template <typename SurfaceZ>
void FreeSpaceCaster::cast(const octomap::point3d& origin, const octomap::point3d& end,
                           SurfaceZ&& surface_z) {
  const double o[3] = {origin.x(), origin.y(), origin.z()};
  const double d[3] = {double(end.x()) - o[0], double(end.y()) - o[1], double(end.z()) - o[2]};
  const double len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double length = std::sqrt(len2);
  int key[3] = {keyOf(o[0]), keyOf(o[1]), keyOf(o[2])};
  const int end_key[3] = {keyOf(end.x()), keyOf(end.y()), keyOf(end.z())};
  if (key[0] == end_key[0] && key[1] == end_key[1] && key[2] == end_key[2]) return;
  if (!(length > 0)) return;

  int step[3];
  double t_max[3], t_delta[3];
  for (int i = 0; i < 3; ++i) {
    const double u = d[i] / length;
    step[i] = u > 0 ? 1 : (u < 0 ? -1 : 0);
    if (step[i] != 0) {
      const double border = coord(key[i]) + step[i] * 0.5 * res_;
      t_max[i] = (border - o[i]) / u;
      t_delta[i] = res_ / std::abs(u);
    } else {
      t_max[i] = t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  const double pass_margin = 0.25 * res_;
  const unsigned mask = (1u << shift_) - 1u;
  uint32_t cached[3] = {~0u, ~0u, ~0u};
  uint64_t* words = nullptr;
  for (;;) {
    // Visit key.
    ++crossings_;
    const uint32_t k0 = static_cast<uint32_t>(key[0]), k1 = static_cast<uint32_t>(key[1]),
                   k2 = static_cast<uint32_t>(key[2]);
    const uint32_t b0 = k0 >> shift_, b1 = k1 >> shift_, b2 = k2 >> shift_;
    if (b0 != cached[0] || b1 != cached[1] || b2 != cached[2]) {
      words = blockWords(b0, b1, b2);
      cached[0] = b0;
      cached[1] = b1;
      cached[2] = b2;
    }
    if (words) {
      const uint64_t bit = mortonOf(k0 & mask, k1 & mask, k2 & mask);
      const std::size_t w = bit >> 6;
      const uint64_t m = uint64_t{1} << (bit & 63);
      uint64_t* freed = words + words_per_bitset_;
      if (!(freed[w] & m)) {
        float zs;
        const octomap::OcTreeKey okey(static_cast<uint16_t>(k0), static_cast<uint16_t>(k1),
                                      static_cast<uint16_t>(k2));
        const uint64_t packed = (uint64_t{k0} << 32) | (uint64_t{k1} << 16) | k2;
        if (!(words[w] & m)) {
          zs = surface_z(okey);
          if (std::isnan(zs)) {
            freed[w] |= m;
            zs = std::numeric_limits<float>::quiet_NaN();
          } else {
            words[w] |= m;
            surface_[packed] = zs;
          }
        } else {
          zs = surface_[packed];
        }
        if (!std::isnan(zs)) {
          const double c[3] = {coord(key[0]), coord(key[1]), coord(key[2])};
          const double t = std::clamp(
              ((c[0] - o[0]) * d[0] + (c[1] - o[1]) * d[1] + (c[2] - o[2]) * d[2]) / len2, 0.0,
              1.0);
          // Below the measured surface: evidence against it. Above: the ray passed over it.
          if (o[2] + t * d[2] < zs - pass_margin) freed[w] |= m;
        }
      }
    }
    // Step to the next voxel.
    int dim = 0;
    if (t_max[1] < t_max[dim]) dim = 1;
    if (t_max[2] < t_max[dim]) dim = 2;
    key[dim] += step[dim];
    t_max[dim] += t_delta[dim];
    if (key[0] == end_key[0] && key[1] == end_key[1] && key[2] == end_key[2]) break;
    if (std::min(std::min(t_max[0], t_max[1]), t_max[2]) > length) break;
  }
}

}  // namespace octotrav
