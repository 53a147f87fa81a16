#include <gtest/gtest.h>

#include "octree_trav/image/Canvas.h"

namespace octotrav::image {
namespace {

int countInk(const RgbaImage& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const Rgba c = img.at(static_cast<uint32_t>(x), static_cast<uint32_t>(y));
      n += c.r < 128 && c.g < 128 && c.b < 128;
    }
  }
  return n;
}

TEST(Canvas, FillsAndConvertsToStraightAlpha) {
  Canvas c(20, 10, Rgba{255, 255, 255, 255});
  c.fillRect(0, 0, 10, 10, Rgba{200, 30, 40, 255});
  const RgbaImage img = c.toImage();
  EXPECT_EQ(img.at(5, 5), (Rgba{200, 30, 40, 255}));
  EXPECT_EQ(img.at(15, 5), (Rgba{255, 255, 255, 255}));
}

TEST(Canvas, TextLandsWhereItIsAligned) {
  Canvas c(200, 40);
  c.text(100, 25, "2 m", 14, Rgba{0, 0, 0, 255}, TextAlign::kRight);
  const RgbaImage img = c.toImage();
  EXPECT_GT(countInk(img, 60, 5, 101, 35), 10);
  EXPECT_EQ(countInk(img, 102, 0, 200, 40), 0);
  EXPECT_GT(c.textWidth("2 m", 14), 5.0);
}

TEST(Canvas, DrawsImagesWithoutSmoothing) {
  RgbaImage small(2, 1);
  small.set(0, 0, Rgba{255, 0, 0, 255});
  small.set(1, 0, Rgba{0, 0, 255, 255});
  Canvas c(40, 20);
  c.drawImage(small, 0, 0, 10);
  const RgbaImage img = c.toImage();
  EXPECT_EQ(img.at(9, 5), (Rgba{255, 0, 0, 255}));
  EXPECT_EQ(img.at(10, 5), (Rgba{0, 0, 255, 255}));
  EXPECT_EQ(img.at(25, 5), (Rgba{255, 255, 255, 255}));
}

TEST(Canvas, ColourScaleRunsFromLowAtTheBottom) {
  Canvas c(120, 140);
  c.colourScale(
      10, 20, 20, 100,
      [](double v) {
        return Rgba{static_cast<uint8_t>(255 * v), 0, static_cast<uint8_t>(255 * (1 - v)), 255};
      },
      0.0, 1.0, "t", 3, 1);
  const RgbaImage img = c.toImage();
  const Rgba top = img.at(20, 22), bottom = img.at(20, 117);
  EXPECT_GT(top.r, 240);
  EXPECT_LT(bottom.r, 15);
  EXPECT_GT(bottom.b, 240);
  EXPECT_GT(countInk(img, 32, 10, 120, 130), 10) << "tick labels";
}

}  // namespace
}  // namespace octotrav::image
