#include "octree_trav/image/GridPicture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "octree_trav/image/Canvas.h"
#include "octree_trav/image/PngWriter.h"

namespace octotrav::image {

namespace {

constexpr int kMargin = 12;
constexpr int kTitleHeight = 28;
constexpr int kBelowMap = 48;  // scale bar and its label
constexpr int kLegendWidth = 190;
constexpr int kLegendHeight = 300;
constexpr int kTargetMapPixels = 800;
constexpr uint64_t kMaxImagePixels = uint64_t{1} << 28;

const Rgba kRed{205, 35, 35, 255};
const Rgba kGrey{150, 150, 150, 255};
const Rgba kInk{0, 0, 0, 255};

// A 1, 2 or 5 times a power of ten close to a quarter of the map's width.
double niceLength(double span_m) {
  const double target = std::max(span_m / 4.0, 1e-3);
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * p <= target) return m * p;
  }
  return p;
}

std::string lengthLabel(double m) {
  char buf[32];
  if (m >= 1.0) {
    std::snprintf(buf, sizeof buf, "%g m", m);
  } else {
    std::snprintf(buf, sizeof buf, "%g cm", m * 100.0);
  }
  return buf;
}

}  // namespace

Rgba cellColour(TravState state, float t, double t_threshold) {
  if (state == TravState::kNonTraversable) return kRed;
  if (state != TravState::kTraversable || !std::isfinite(t)) return kGrey;
  // t = 0 bright green, towards t_th a darker, yellower green: still clearly green.
  const double f = std::clamp(t_threshold > 0 ? t / t_threshold : 0.0, 0.0, 1.0);
  return Rgba{static_cast<uint8_t>(30 + 90 * f), static_cast<uint8_t>(215 - 75 * f),
              static_cast<uint8_t>(40 - 20 * f), 255};
}

GridPictureLayout layoutGridPicture(const Grid2D& grid, const GridPictureOptions& options) {
  GridPictureLayout l;
  l.cells_x = grid.width;
  l.cells_y = grid.rows;
  const uint32_t longest = std::max<uint32_t>(1, std::max(grid.width, grid.rows));
  l.cell_pixels = options.cell_pixels > 0
                      ? options.cell_pixels
                      : std::clamp(static_cast<int>(kTargetMapPixels / longest), 1, 8);
  const int map_w = static_cast<int>(grid.width) * l.cell_pixels;
  const int map_h = static_cast<int>(grid.rows) * l.cell_pixels;
  l.map_x = kMargin;
  l.map_y = kMargin + kTitleHeight;
  l.image_width = static_cast<uint32_t>(std::max(map_w, 160) + 3 * kMargin + kLegendWidth);
  l.image_height = static_cast<uint32_t>(
      std::max(l.map_y + map_h + kBelowMap, kMargin + kTitleHeight + kLegendHeight));
  return l;
}

Result<RgbaImage> renderGridPicture(const Grid2D& grid, const GridPictureOptions& options) {
  const std::size_t n = static_cast<std::size_t>(grid.width) * grid.rows;
  if (n == 0) return Status::invalid("renderGridPicture: the 2D projection has no cells");
  const GridPictureLayout l = layoutGridPicture(grid, options);
  // Refuse rather than try to allocate gigabytes for a picture nobody can open.
  if (static_cast<uint64_t>(l.image_width) * l.image_height > kMaxImagePixels) {
    return Status::invalid("renderGridPicture: a " + std::to_string(l.image_width) + " x " +
                           std::to_string(l.image_height) +
                           " pixel picture is too large; use fewer pixels per cell or a coarser "
                           "resolution");
  }
  if (grid.state.size() != n || grid.t.size() != n) {
    return Status::invalid("renderGridPicture: the grid's state/t arrays do not match " +
                           std::to_string(grid.width) + " x " + std::to_string(grid.rows));
  }

  // The map itself at one pixel per cell, north up; the canvas scales it without smoothing.
  RgbaImage cells(grid.width, grid.rows);
  for (uint32_t iy = 0; iy < grid.rows; ++iy) {
    for (uint32_t ix = 0; ix < grid.width; ++ix) {
      const std::size_t i = static_cast<std::size_t>(iy) * grid.width + ix;
      cells.set(ix, grid.rows - 1 - iy,
                cellColour(static_cast<TravState>(grid.state[i]), grid.t[i], options.t_threshold));
    }
  }

  Canvas canvas(l.image_width, l.image_height);
  const double map_w = static_cast<double>(grid.width) * l.cell_pixels;
  const double map_h = static_cast<double>(grid.rows) * l.cell_pixels;
  canvas.drawImage(cells, l.map_x, l.map_y, l.cell_pixels);
  canvas.strokeRect(l.map_x - 0.5, l.map_y - 0.5, map_w + 1, map_h + 1, kInk);

  char buf[160];
  std::string title = options.title;
  if (title.empty()) {
    std::snprintf(buf, sizeof buf, "2D projection at z = %.2f m, %.3g m cells", grid.height,
                  grid.resolution);
    title = buf;
  }
  canvas.text(l.map_x, kMargin + 16, title, 14, kInk);

  // Scale bar under the map.
  const double span_m = grid.width * grid.resolution;
  const double bar_m = niceLength(span_m);
  const double px_per_m = l.cell_pixels / grid.resolution;
  canvas.scaleBar(l.map_x, l.map_y + map_h + 14, bar_m * px_per_m, lengthLabel(bar_m));

  // Legend beside the map: north arrow, the three states, the colour scale of t.
  const double lx = l.map_x + std::max(map_w, 160.0) + 2 * kMargin;
  double ly = l.map_y;
  canvas.line(lx + 7, ly + 34, lx + 7, ly + 4, kInk, 2);
  canvas.line(lx + 7, ly + 4, lx + 2, ly + 12, kInk, 2);
  canvas.line(lx + 7, ly + 4, lx + 12, ly + 12, kInk, 2);
  canvas.text(lx + 20, ly + 24, "N (+y up)", 12, kInk);
  ly += 48;
  canvas.legendEntry(lx, ly, cellColour(TravState::kTraversable, 0.f, options.t_threshold),
                     "traversable");
  canvas.legendEntry(lx, ly + 22, kRed, "non-traversable");
  canvas.legendEntry(lx, ly + 44, kGrey, "unknown");
  ly += 92;
  const double t_th = options.t_threshold;
  canvas.colourScale(
      lx, ly, 18, 120,
      [t_th](double t) { return cellColour(TravState::kTraversable, static_cast<float>(t), t_th); },
      0.0, t_th, "t (cost, 0 = flat; unitless)", 3, 2);
  std::snprintf(buf, sizeof buf, "origin %.2f, %.2f m", grid.origin_x, grid.origin_y);
  canvas.text(lx, ly + 150, buf, 11, kInk);
  return canvas.toImage();
}

Status writeGridPng(const Grid2D& grid, const std::string& path,
                    const GridPictureOptions& options) {
  Result<RgbaImage> img = renderGridPicture(grid, options);
  if (!img.isOk()) return img.status();
  return writePng(img.value(), path);
}

}  // namespace octotrav::image
