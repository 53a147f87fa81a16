#include "octree_trav/image/RgbaImage.h"

#include <algorithm>

#include "octree_trav/Assert.h"

namespace octotrav::image {

RgbaImage::RgbaImage(uint32_t width, uint32_t height, Rgba fill)
    : width_(width), height_(height), bytes_(static_cast<std::size_t>(width) * height * 4) {
  for (std::size_t i = 0; i < bytes_.size(); i += 4) {
    bytes_[i] = fill.r;
    bytes_[i + 1] = fill.g;
    bytes_[i + 2] = fill.b;
    bytes_[i + 3] = fill.a;
  }
}

Rgba RgbaImage::at(uint32_t x, uint32_t y) const {
  OCTOTRAV_ASSERT(x < width_ && y < height_, "RgbaImage::at outside the image");
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 4;
  return Rgba{bytes_[i], bytes_[i + 1], bytes_[i + 2], bytes_[i + 3]};
}

void RgbaImage::set(uint32_t x, uint32_t y, Rgba c) {
  OCTOTRAV_ASSERT(x < width_ && y < height_, "RgbaImage::set outside the image");
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 4;
  bytes_[i] = c.r;
  bytes_[i + 1] = c.g;
  bytes_[i + 2] = c.b;
  bytes_[i + 3] = c.a;
}

void RgbaImage::fillRect(int x, int y, int w, int h, Rgba c) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(static_cast<int>(width_), x + w);
  const int y1 = std::min(static_cast<int>(height_), y + h);
  for (int yy = y0; yy < y1; ++yy) {
    for (int xx = x0; xx < x1; ++xx) set(static_cast<uint32_t>(xx), static_cast<uint32_t>(yy), c);
  }
}

}  // namespace octotrav::image
