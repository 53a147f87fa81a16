// The only file of the command line that writes point clouds with PCL.
#include "PlyWriter.h"

#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "VoxelColour.h"
#include "octree_trav/util/AtomicFile.h"

namespace octotrav::cli {

Result<std::size_t> writeSurfacePly(const TraversabilityMap& map, const std::string& path) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  map.index().forEach([&](const IndexedVoxel& v) {
    if (!v.surface()) return;
    const octomap::point3d c = map.tree().keyToCoord(v.key());
    const Rgb rgb = voxelColour(map, v);
    pcl::PointXYZRGB p(rgb.r, rgb.g, rgb.b);
    p.x = c.x();
    p.y = c.y();
    p.z = c.z();
    cloud.push_back(p);
  });
  if (cloud.empty()) return Status::invalid("export --ply: the map has no surface voxel");
  Status st = util::writeFileAtomically(path, "PLY", [&cloud](const std::string& temp) {
    pcl::PLYWriter writer;
    if (writer.write(temp, cloud, /*binary=*/true, /*use_camera=*/false) != 0) {
      return Status::io("export --ply: PCL cannot write '" + temp + "'");
    }
    return Status::ok();
  });
  if (!st.isOk()) return st;
  return cloud.size();
}

}  // namespace octotrav::cli
