#pragma once

#include <functional>
#include <string>

#include "octree_trav/image/RgbaImage.h"

// cairo stays out of this header: users of the canvas do not need its include path.
struct _cairo;
struct _cairo_surface;

namespace octotrav::image {

enum class TextAlign { kLeft, kCenter, kRight };

/// A cairo drawing surface for the parts of pictures that need vector drawing and text: labels,
/// legends, scale bars and colour scales with units. Coordinates are pixels, origin at the top
/// left, y down. Shared by the map pictures, the tactile pictures and the scenario reports.
class Canvas {
 public:
  /// @throws std::runtime_error when cairo cannot allocate the surface
  Canvas(uint32_t width, uint32_t height, Rgba background = Rgba{255, 255, 255, 255});
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }

  void fillRect(double x, double y, double w, double h, Rgba c);
  void strokeRect(double x, double y, double w, double h, Rgba c, double line_width = 1.0);
  void line(double x0, double y0, double x1, double y1, Rgba c, double line_width = 1.0);
  /// Draws `s` with its baseline at y; size is the font's em size in pixels.
  void text(double x, double y, const std::string& s, double size_px, Rgba c,
            TextAlign align = TextAlign::kLeft);
  /// Width of `s` in pixels at size_px.
  double textWidth(const std::string& s, double size_px);
  /// Draws img with its top-left at (x, y), each pixel a scale x scale block (no smoothing).
  void drawImage(const RgbaImage& img, double x, double y, double scale);
  /// A vertical colour scale: value `lo` at the bottom, `hi` at the top, `ticks` labelled ticks
  /// (>= 2) on its right with `decimals` decimals, and `label` (name and unit) above it.
  void colourScale(double x, double y, double w, double h,
                   const std::function<Rgba(double)>& colour_at, double lo, double hi,
                   const std::string& label, int ticks = 5, int decimals = 2);
  /// A horizontal scale bar of length_px pixels standing for `label` (e.g. "2 m"), left end at
  /// (x, y).
  void scaleBar(double x, double y, double length_px, const std::string& label);
  /// A legend entry: a swatch and its label, swatch top-left at (x, y).
  void legendEntry(double x, double y, Rgba c, const std::string& label);

  /// The picture so far, in straight (not premultiplied) alpha.
  RgbaImage toImage() const;

 private:
  void setColour(Rgba c);
  uint32_t width_, height_;
  _cairo_surface* surface_ = nullptr;
  _cairo* cr_ = nullptr;
};

}  // namespace octotrav::image
