#include <gtest/gtest.h>
#include <octomap/AbstractOcTree.h>
#include <octomap/ColorOcTree.h>

#include <cmath>
#include <memory>

#include "CliTestSupport.h"
#include "octree_trav/TraversabilityMap.h"
#include "octree_trav/image/GridPicture.h"
#include "octree_trav/image/PngReader.h"

namespace octotrav::cli_test {
namespace {

class ExportCommand : public SceneMapTest {};

bool isGreen(image::Rgba c) { return c.g > c.r + 60 && c.g > c.b + 60; }
bool isRed(image::Rgba c) { return c.r > c.g + 60 && c.r > c.b + 60; }

TEST_F(ExportCommand, PngShowsFloorGreenAndWallSideRed) {
  const std::string png = dir_.file("floor.png");
  const RunResult r =
      runOctotrav({"export", map_, "--png", png, "--height", "0", "--cell-pixels", "8"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  Result<image::RgbaImage> img = image::readPng(png);
  ASSERT_TRUE(img.isOk()) << img.status().message();

  // Where the cells are: the same projection, laid out as the picture lays it out.
  Result<std::unique_ptr<TraversabilityMap>> map = TraversabilityMap::load(map_, RobotParams{});
  ASSERT_TRUE(map.isOk()) << map.status().message();
  const Grid2D grid = map.value()->project(0.0);
  image::GridPictureOptions opt;
  opt.cell_pixels = 8;
  const image::GridPictureLayout layout = image::layoutGridPicture(grid, opt);
  EXPECT_EQ(img->width(), layout.image_width);
  EXPECT_EQ(img->height(), layout.image_height);
  EXPECT_GE(img->width(), grid.width * 8);
  auto pixelAt = [&](double x, double y) {
    const auto ix = static_cast<uint32_t>(std::floor((x - grid.origin_x) / grid.resolution));
    const auto iy = static_cast<uint32_t>(std::floor((y - grid.origin_y) / grid.resolution));
    EXPECT_LT(ix, grid.width);
    EXPECT_LT(iy, grid.rows);
    return img->at(static_cast<uint32_t>(layout.cellLeft(ix) + 4),
                   static_cast<uint32_t>(layout.cellTop(iy) + 4));
  };
  const image::Rgba floor = pixelAt(0.05, 0.05);
  EXPECT_TRUE(isGreen(floor)) << int(floor.r) << "," << int(floor.g) << "," << int(floor.b);
  const image::Rgba wall_side = pixelAt(1.75, 0.05);
  EXPECT_TRUE(isRed(wall_side)) << int(wall_side.r) << "," << int(wall_side.g) << ","
                                << int(wall_side.b);
}

TEST_F(ExportCommand, PngNeedsHeightAndSomethingToExport) {
  EXPECT_EQ(runOctotrav({"export", map_, "--png", dir_.file("a.png")}).exit_code, 2);
  EXPECT_EQ(runOctotrav({"export", map_}).exit_code, 2);
  EXPECT_EQ(runOctotrav({"export", map_, "--png", dir_.file("a.png"), "--height", "nan"}).exit_code,
            2);
  EXPECT_FALSE(fileExists(dir_.file("a.png")));
  // An output folder that does not exist: a clear error naming it.
  const RunResult r = runOctotrav({"export", map_, "--ply", dir_.file("no/such/folder/a.ply")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no/such/folder"), std::string::npos) << r.err;
}

TEST_F(ExportCommand, PlyHoldsEverySurfaceVoxel) {
  const RunResult r = runOctotrav({"export", map_, "--ply", dir_.file("s.ply")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string ply = readText(dir_.file("s.ply"));
  ASSERT_EQ(ply.substr(0, 4), "ply\n");
  EXPECT_NE(ply.find("format binary_little_endian"), std::string::npos);
  EXPECT_NE(ply.find("property uchar red"), std::string::npos) << ply.substr(0, 400);
  const RunResult info = runOctotrav({"info", map_});
  const std::string surface = keyValue(info.out, "surface_voxels");
  EXPECT_NE(ply.find("element vertex " + surface + "\n"), std::string::npos) << ply.substr(0, 400);
}

TEST_F(ExportCommand, ColorOcTreeReadableByPlainOctomap) {
  const std::string path = dir_.file("color.ot");
  const RunResult r = runOctotrav({"export", map_, "--color-ot", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(path));
  ASSERT_NE(tree, nullptr);
  auto* color = dynamic_cast<octomap::ColorOcTree*>(tree.get());
  ASSERT_NE(color, nullptr) << "tree type " << tree->getTreeType();
  EXPECT_DOUBLE_EQ(color->getResolution(), 0.1);
  const octomap::ColorOcTreeNode* floor = color->search(0.05, 0.05, 0.05);
  ASSERT_NE(floor, nullptr);
  EXPECT_TRUE(color->isNodeOccupied(floor));
  EXPECT_GT(floor->getColor().g, floor->getColor().r + 100);
  const octomap::ColorOcTreeNode* wall_side = color->search(1.75, 0.05, 0.05);
  ASSERT_NE(wall_side, nullptr);
  EXPECT_GT(wall_side->getColor().r, wall_side->getColor().g + 100);
}

TEST_F(ExportCommand, ColorOcTreeOpensInStockConvertOctree) {
  const std::string convert = OCTOTRAV_CONVERT_OCTREE;
  if (convert.empty()) GTEST_SKIP() << "convert_octree (octomap-tools) is not on this machine";
  const std::string path = dir_.file("color.ot");
  ASSERT_EQ(runOctotrav({"export", map_, "--color-ot", path}).exit_code, 0);
  const RunResult c = runProgram(convert, {path, dir_.file("copy.ot")});
  ASSERT_EQ(c.exit_code, 0) << c.out << c.err;
  EXPECT_NE((c.out + c.err).find("ColorOcTree"), std::string::npos) << c.out << c.err;
  std::unique_ptr<octomap::AbstractOcTree> copy(
      octomap::AbstractOcTree::read(dir_.file("copy.ot")));
  ASSERT_NE(copy, nullptr);
  EXPECT_NE(dynamic_cast<octomap::ColorOcTree*>(copy.get()), nullptr);
}

}  // namespace
}  // namespace octotrav::cli_test
