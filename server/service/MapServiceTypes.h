#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "octree_trav/Grid2D.h"
#include "octree_trav/TraversabilityMap.h"
#include "octree_trav/VoxelAnswer.h"
#include "octree_trav/query/PathCost.h"

namespace octotrav::server {

/// A pose in the map frame: position [m] and unit quaternion (w, x, y, z).
struct PoseIn {
  double x = 0, y = 0, z = 0;
  double qw = 1, qx = 0, qy = 0, qz = 0;
};

/// One LiDAR scan: points in the sensor frame and the sensor pose T_W_S.
struct ScanIn {
  double stamp_s = 0;      ///< time of the scan [s]
  PoseIn sensor_pose;      ///< T_W_S [m, map frame]
  std::vector<float> xyz;  ///< x0 y0 z0 x1 ... [m, sensor frame]
};

struct PoseStampedIn {
  double stamp_s = 0;  ///< [s]
  PoseIn pose;         ///< T_W_B, base in the map frame
};

struct FlippersIn {
  double stamp_s = 0;                  ///< [s]
  std::array<double, 4> angles_rad{};  ///< fl, fr, bl, br [rad]
};

struct TactileIn {
  double stamp_s = 0;      ///< [s]
  std::string module_id;   ///< MAC address of the module's radio
  int rows = 0, cols = 0;  ///< contact points
  std::vector<float> raw;  ///< rows * cols raw readings, row-major
};

/// What a change did: the revision it produced and the voxels it changed (the MapUpdate).
struct MapChange {
  uint64_t revision = 0;
  double resolution = 0;
  std::vector<VoxelAnswer> changed;  ///< found == false: no longer a surface voxel
  /// The service made it by itself (the traversability refresh after idle input or before a
  /// save), not a call that returned it.
  bool by_service = false;
};

struct VoxelList {
  uint64_t revision = 0;
  std::vector<VoxelAnswer> voxels;
};

struct BoxPage {
  uint64_t revision = 0;
  std::vector<VoxelAnswer> voxels;
  uint32_t total = 0;        ///< voxels in the box
  uint32_t next_offset = 0;  ///< offset of the next page (total after the last one)
  bool more = false;
};

/// The core's path cost (octree_trav/query/PathCost.h) and the revision that answered.
struct PathAnswer {
  uint64_t revision = 0;
  PathCost path;
};

struct GridAnswer {
  uint64_t revision = 0;
  Grid2D grid;
};

/// Counters and the state of the map, as the status topic and the stats service report them.
struct ServiceStats {
  uint64_t revision = 0;
  double resolution = 0;
  MapCounts counts;
  uint64_t scans = 0, poses = 0, flipper_states = 0, tactile_frames = 0;
  double scan_rate_hz = 0, pose_rate_hz = 0, flipper_rate_hz = 0, tactile_rate_hz = 0;
  std::map<std::string, uint64_t> refused;  ///< reason -> count
  std::string last_error;
  PredictionMemo::Stats predictions;  ///< the kept predictions of the copy that answers now
};

}  // namespace octotrav::server
