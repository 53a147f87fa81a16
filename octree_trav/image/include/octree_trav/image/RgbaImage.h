#pragma once

#include <cstdint>
#include <vector>

namespace octotrav::image {

/// One 8-bit straight-alpha RGBA colour.
struct Rgba {
  uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
  bool operator!=(const Rgba& o) const { return !(*this == o); }
};

/// An 8-bit RGBA raster, row-major from the top-left pixel (row 0 is the top of the picture).
class RgbaImage {
 public:
  RgbaImage() = default;
  /// @param width, height in pixels; @param fill initial colour of every pixel
  RgbaImage(uint32_t width, uint32_t height, Rgba fill = Rgba{255, 255, 255, 255});

  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }

  Rgba at(uint32_t x, uint32_t y) const;
  void set(uint32_t x, uint32_t y, Rgba c);
  /// Fills the rectangle [x, x+w) x [y, y+h), clipped to the image.
  void fillRect(int x, int y, int w, int h, Rgba c);

  /// Raw bytes, 4 per pixel (r, g, b, a), rows top to bottom.
  const std::vector<uint8_t>& bytes() const { return bytes_; }
  std::vector<uint8_t>& mutableBytes() { return bytes_; }

 private:
  uint32_t width_ = 0, height_ = 0;
  std::vector<uint8_t> bytes_;
};

}  // namespace octotrav::image
