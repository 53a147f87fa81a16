#pragma once

namespace octotrav {

/// How a scan's rays are cast into the tree (docs/traversability.md, "Insertion").
enum class InsertionMode {
  /// One ray per endpoint voxel, free space gathered in a per-scan voxel bitmap and the tree
  /// updated once, in key (Morton) order: the default.
  kFast,
  /// One ray per point, keys hashed, one tree descent per key, as OctoMap's insertPointCloud.
  /// The reference the fast path is measured against.
  kExact,
};

}  // namespace octotrav
