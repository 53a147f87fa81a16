#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace octotrav::client {

/// Traversability states as on the wire (docs/design.md section 2).
enum class State : int8_t { kTraversable = 0, kNonTraversable = 1, kUnknown = 2 };
/// Voxel flag bits as on the wire.
constexpr uint8_t kFlagTouched = 0x01;

struct Point {
  double x = 0, y = 0, z = 0;  ///< [m, map frame unless said otherwise]
};

/// Position [m] and unit quaternion (w, x, y, z).
struct Pose {
  double x = 0, y = 0, z = 0;
  double qw = 1, qx = 0, qy = 0, qz = 0;
};

/// One voxel of an answer or an update.
struct Voxel {
  bool found = false;             ///< a surface voxel answered
  std::array<uint16_t, 3> key{};  ///< OctoMap key
  double x = 0, y = 0, z = 0;     ///< voxel centre, or the query point when !found [m, map]
  State state = State::kUnknown;
  float t = 0, sigma2 = 0;  ///< NaN when unknown
  uint8_t flags = 0;        ///< kFlagTouched
};

struct BoxPage {
  uint64_t revision = 0;
  std::vector<Voxel> voxels;
  uint32_t total = 0;        ///< voxels in the box
  uint32_t next_offset = 0;  ///< offset of the next page
  bool more = false;         ///< another page follows
};

struct PathCost {
  uint64_t revision = 0;
  double cost = 0;   ///< sum of t * step length [m]
  double max_t = 0;  ///< NaN when no sample was known
  bool blocked = false;
  Point first_blocked;       ///< NaN when not blocked
  double touched_share = 0;  ///< 0..1
  double length = 0;         ///< [m]
  uint32_t samples = 0;
};

/// A 2D projection laid out as nav_msgs/OccupancyGrid.
struct Grid {
  uint64_t revision = 0;
  double resolution = 0;                          ///< cell edge [m]
  double origin_x = 0, origin_y = 0, height = 0;  ///< lower-left corner of cell (0, 0) [m]
  uint32_t width = 0, rows = 0;                   ///< cells along x and y
  std::vector<int8_t> data;                       ///< row-major, round(100 t), -1 unknown
};

/// The server's status (rt/octotrav/status, the stats service).
struct Stats {
  uint64_t revision = 0;
  double resolution = 0;
  Point bounds_min, bounds_max;
  uint64_t leaf_nodes = 0, occupied_voxels = 0, free_voxels = 0, surface_voxels = 0;
  uint64_t traversable = 0, non_traversable = 0, unknown_surface = 0, touched = 0;
  uint64_t scans = 0, poses = 0, flipper_states = 0, tactile_frames = 0;
  double scan_rate_hz = 0, pose_rate_hz = 0, flipper_rate_hz = 0, tactile_rate_hz = 0;
  std::map<std::string, uint64_t> refused;  ///< reason -> count
  std::string last_error;
};

/// rt/octotrav/updates: the voxels one change of the map changed.
struct MapUpdate {
  uint64_t revision = 0;
  double resolution = 0;
  std::vector<Voxel> voxels;
};

/// The server answered with a non-zero status.
class ServiceError : public std::runtime_error {
 public:
  ServiceError(int32_t status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  int32_t status() const { return status_; }

 private:
  int32_t status_;
};

/// No answer (or no server) within the timeout.
class TimeoutError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace octotrav::client
