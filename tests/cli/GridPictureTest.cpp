#include <gtest/gtest.h>

#include <cmath>

#include "octree_trav/image/GridPicture.h"

namespace octotrav::image {
namespace {

// 3 x 2 cells: bottom row traversable (t 0), non-traversable, unknown; top row traversable
// (t 0.4), unknown, traversable (t 0).
Grid2D smallGrid() {
  Grid2D g;
  g.width = 3;
  g.rows = 2;
  g.resolution = 0.5;
  g.origin_x = -1.0;
  g.origin_y = 2.0;
  const auto T = static_cast<int8_t>(TravState::kTraversable);
  const auto N = static_cast<int8_t>(TravState::kNonTraversable);
  const auto U = static_cast<int8_t>(TravState::kUnknown);
  g.state = {T, N, U, T, U, T};
  const float nan = std::nanf("");
  g.t = {0.f, 1.f, nan, 0.4f, nan, 0.f};
  g.data = {0, 100, -1, 40, -1, 0};
  return g;
}

Rgba centreOf(const RgbaImage& img, const GridPictureLayout& l, uint32_t ix, uint32_t iy) {
  return img.at(static_cast<uint32_t>(l.cellLeft(ix) + l.cell_pixels / 2),
                static_cast<uint32_t>(l.cellTop(iy) + l.cell_pixels / 2));
}

TEST(GridPicture, CellsColouredByStateWithNorthUp) {
  const Grid2D g = smallGrid();
  GridPictureOptions opt;
  opt.cell_pixels = 10;
  Result<RgbaImage> img = renderGridPicture(g, opt);
  ASSERT_TRUE(img.isOk()) << img.status().message();
  const GridPictureLayout l = layoutGridPicture(g, opt);
  EXPECT_EQ(img->width(), l.image_width);
  EXPECT_EQ(img->height(), l.image_height);
  // Row 0 of the grid is the bottom row of the map: its cells lie below row 1's.
  EXPECT_GT(l.cellTop(0), l.cellTop(1));
  EXPECT_EQ(centreOf(img.value(), l, 0, 0), cellColour(TravState::kTraversable, 0.f, 0.5));
  EXPECT_EQ(centreOf(img.value(), l, 1, 0), cellColour(TravState::kNonTraversable, 1.f, 0.5));
  EXPECT_EQ(centreOf(img.value(), l, 2, 0), cellColour(TravState::kUnknown, NAN, 0.5));
  EXPECT_EQ(centreOf(img.value(), l, 0, 1), cellColour(TravState::kTraversable, 0.4f, 0.5));
  EXPECT_EQ(centreOf(img.value(), l, 1, 1), cellColour(TravState::kUnknown, NAN, 0.5));
}

TEST(GridPicture, ColoursReadAsTheirStates) {
  const Rgba green = cellColour(TravState::kTraversable, 0.f, 0.5);
  const Rgba dim = cellColour(TravState::kTraversable, 0.45f, 0.5);
  const Rgba red = cellColour(TravState::kNonTraversable, 1.f, 0.5);
  const Rgba grey = cellColour(TravState::kUnknown, NAN, 0.5);
  EXPECT_GT(green.g, green.r + 100);
  EXPECT_GT(dim.g, dim.r);  // still green, but shaded
  EXPECT_LT(dim.g, green.g);
  EXPECT_GT(red.r, red.g + 100);
  EXPECT_EQ(grey.r, grey.g);
  EXPECT_EQ(grey.g, grey.b);
}

TEST(GridPicture, LegendAndScaleBarAreDrawn) {
  const Grid2D g = smallGrid();
  GridPictureOptions opt;
  opt.cell_pixels = 10;
  Result<RgbaImage> img = renderGridPicture(g, opt);
  ASSERT_TRUE(img.isOk());
  const GridPictureLayout l = layoutGridPicture(g, opt);
  // Right of the map is the legend: it holds the three state colours as swatches.
  int green = 0, red = 0, dark = 0;
  const Rgba traversable = cellColour(TravState::kTraversable, 0.f, 0.5);
  const Rgba blocked = cellColour(TravState::kNonTraversable, 1.f, 0.5);
  for (uint32_t y = 0; y < img->height(); ++y) {
    for (uint32_t x = static_cast<uint32_t>(l.map_x + 3 * l.cell_pixels + 2); x < img->width();
         ++x) {
      const Rgba c = img->at(x, y);
      green += c == traversable;
      red += c == blocked;
      dark += c.r < 60 && c.g < 60 && c.b < 60;
    }
  }
  EXPECT_GT(green, 50);
  EXPECT_GT(red, 50);
  EXPECT_GT(dark, 100) << "labels and arrow";
  // The scale bar: a black bar under the map.
  const uint32_t bar_y = static_cast<uint32_t>(l.map_y + 2 * l.cell_pixels + 15);
  EXPECT_EQ(img->at(static_cast<uint32_t>(l.map_x + 2), bar_y), (Rgba{0, 0, 0, 255}));
}

TEST(GridPicture, RefusesEmptyOrInconsistentGrids) {
  EXPECT_EQ(renderGridPicture(Grid2D{}, {}).status().code(), StatusCode::kInvalidArgument);
  Grid2D g = smallGrid();
  g.t.pop_back();
  EXPECT_EQ(renderGridPicture(g, {}).status().code(), StatusCode::kInvalidArgument);
  // A picture past 2^28 pixels is refused before anything is allocated.
  Grid2D huge = smallGrid();
  huge.width = 40000;
  huge.rows = 40000;
  GridPictureOptions opt;
  opt.cell_pixels = 1;
  const Status too_big = renderGridPicture(huge, opt).status();
  EXPECT_EQ(too_big.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(too_big.message().find("too large"), std::string::npos) << too_big.message();
}

}  // namespace
}  // namespace octotrav::image
