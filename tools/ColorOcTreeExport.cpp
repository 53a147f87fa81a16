#include "ColorOcTreeExport.h"

#include <octomap/ColorOcTree.h>

#include <fstream>

#include "VoxelColour.h"
#include "octree_trav/util/AtomicFile.h"

namespace octotrav::cli {

namespace {

// Pruned occupied leaves bigger than this many voxels a side are left out (they carry no
// traversability and would blow up the file).
constexpr int kMaxExpandedEdge = 16;

}  // namespace

Result<std::size_t> writeColorOcTree(const TraversabilityMap& map, const std::string& path) {
  const TravOcTree& tree = map.tree();
  const double res = tree.getResolution();
  octomap::ColorOcTree color(res);
  color.setProbHit(tree.getProbHit());
  color.setProbMiss(tree.getProbMiss());
  color.setClampingThresMin(tree.getClampingThresMin());
  color.setClampingThresMax(tree.getClampingThresMax());
  color.setOccupancyThres(tree.getOccupancyThres());
  std::size_t written = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const float log_odds = it->getLogOdds();
    const int edge = static_cast<int>(std::lround(it.getSize() / res));
    if (edge > kMaxExpandedEdge) continue;
    const octomap::point3d c = it.getCoordinate();
    const double lo = -0.5 * it.getSize() + 0.5 * res;
    for (int ix = 0; ix < edge; ++ix) {
      for (int iy = 0; iy < edge; ++iy) {
        for (int iz = 0; iz < edge; ++iz) {
          octomap::OcTreeKey key;
          const octomap::point3d p(static_cast<float>(c.x() + lo + ix * res),
                                   static_cast<float>(c.y() + lo + iy * res),
                                   static_cast<float>(c.z() + lo + iz * res));
          if (!color.coordToKeyChecked(p, key)) continue;
          color.setNodeValue(key, log_odds, /*lazy_eval=*/true);
          const IndexedVoxel* v = map.index().find(key);
          Rgb rgb = v ? voxelColour(map, *v) : Rgb{90, 90, 90};
          color.setNodeColor(key, rgb.r, rgb.g, rgb.b);
          ++written;
        }
      }
    }
  }
  if (written == 0) return Status::invalid("export --color-ot: the map has no occupied voxel");
  color.updateInnerOccupancy();
  Status st = util::writeFileAtomically(path, "ColorOcTree", [&color](const std::string& temp) {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out || !color.write(out) || !out.flush()) {
      return Status::io("export --color-ot: cannot write '" + temp + "'");
    }
    return Status::ok();
  });
  if (!st.isOk()) return st;
  return written;
}

}  // namespace octotrav::cli
