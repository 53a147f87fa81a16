#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "octree_trav/VoxelAnswer.h"

namespace octotrav::ros2 {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

/// One visualization_msgs/Marker of type CUBE_LIST without DDS. An empty list is sent as
/// DELETE of its (ns, id), since RViz warns about an empty CUBE_LIST.
struct CubeList {
  std::string ns;
  int32_t id = 0;
  std::array<double, 3> scale{};  ///< cube edges [m]
  std::vector<std::array<double, 3>> points;
  std::vector<Rgba> colors;  ///< one per point
};

/// The two markers of rt/octotrav/markers: the surface voxels coloured by cost, and the touched
/// voxels as a thin blue plate on top of each. Empty (as made), both are deletes of their own
/// (ns, id), which clears what RViz shows of an emptied map.
struct SurfaceMarkers {
  CubeList surface{"octotrav_surface", 0, {}, {}, {}};
  CubeList touched{"octotrav_touched", 1, {}, {}, {}};
  std::size_t total = 0;  ///< surface voxels in the map
};

/// visualization_msgs/Marker constants used here.
constexpr int32_t kMarkerCubeList = 6;
constexpr int32_t kMarkerAdd = 0;
constexpr int32_t kMarkerDelete = 2;

/// Green (t = 0) to red (t = 1) through yellow; grey for unknown voxels (no score, or a
/// variance too high to trust it).
Rgba costColor(float t, TravState state);

/// Builds both markers from the surface voxels (found answers), at most max_voxels of them
/// (the first ones) so that a large map does not make a sample RViz cannot draw.
SurfaceMarkers buildSurfaceMarkers(const std::vector<VoxelAnswer>& voxels, double resolution,
                                   std::size_t max_voxels);

}  // namespace octotrav::ros2
