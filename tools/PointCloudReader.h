#pragma once

#include <octomap/Pointcloud.h>

#include <cstddef>
#include <string>

#include "octree_trav/Status.h"

namespace octotrav::cli {

/// A scan read from a PCD, PLY or KITTI .bin file, in the file's (sensor) frame.
struct LoadedCloud {
  octomap::Pointcloud points;
  std::size_t points_in_file = 0;
  /// With voxel-grid downsampling, points that cannot be averaged are taken out first (they
  /// would drag centroids): non-finite ones and returns at exactly the sensor origin.
  std::size_t removed_nonfinite = 0;
  std::size_t removed_no_return = 0;
  std::size_t removed_by_voxel_grid = 0;  ///< merged into voxel centroids
};

/// Reads a PCD (ascii, binary, binary_compressed) or PLY file with float x, y, z fields
/// (PointXYZ, PointXYZI and the like; other fields are ignored), or a KITTI Velodyne scan
/// (`.bin`: little-endian float32 x, y, z, remission, 16 bytes a point, no header; a size that
/// is not a multiple of 16 is refused). The header is checked against
/// the file's size before PCL reads it, so a truncated or garbage file is refused with a message
/// instead of being read past its end.
/// @param voxel_m edge of the voxel grid for downsampling [m]; 0 keeps every point
/// @retval kNotFound missing file, kBadFile unreadable or not a point cloud
Result<LoadedCloud> readPointCloud(const std::string& path, double voxel_m);

/// Whether readPointCloud() takes `path` as a KITTI .bin scan (by its extension).
bool isKittiScan(const std::string& path);

}  // namespace octotrav::cli
