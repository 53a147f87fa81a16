#include "octree_trav/image/Canvas.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace octotrav::image {

namespace {

// cairo's ARGB32 is premultiplied, one native-endian 32-bit word per pixel.
uint32_t toCairoPixel(Rgba c) {
  const uint32_t a = c.a;
  const uint32_t r = (c.r * a + 127) / 255, g = (c.g * a + 127) / 255, b = (c.b * a + 127) / 255;
  return (a << 24) | (r << 16) | (g << 8) | b;
}

Rgba fromCairoPixel(uint32_t p) {
  const uint32_t a = p >> 24;
  if (a == 0) return Rgba{0, 0, 0, 0};
  auto un = [a](uint32_t v) {
    return static_cast<uint8_t>(std::min<uint32_t>(255, (v * 255 + a / 2) / a));
  };
  return Rgba{un((p >> 16) & 0xFF), un((p >> 8) & 0xFF), un(p & 0xFF), static_cast<uint8_t>(a)};
}

}  // namespace

Canvas::Canvas(uint32_t width, uint32_t height, Rgba background) : width_(width), height_(height) {
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width),
                                        static_cast<int>(height));
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface_);
    throw std::runtime_error("Canvas: cairo cannot allocate a " + std::to_string(width) + " x " +
                             std::to_string(height) + " surface");
  }
  cr_ = cairo_create(surface_);
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  fillRect(0, 0, width, height, background);
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void Canvas::setColour(Rgba c) {
  cairo_set_source_rgba(cr_, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

void Canvas::fillRect(double x, double y, double w, double h, Rgba c) {
  setColour(c);
  cairo_rectangle(cr_, x, y, w, h);
  cairo_fill(cr_);
}

void Canvas::strokeRect(double x, double y, double w, double h, Rgba c, double line_width) {
  setColour(c);
  cairo_set_line_width(cr_, line_width);
  cairo_rectangle(cr_, x, y, w, h);
  cairo_stroke(cr_);
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgba c, double line_width) {
  setColour(c);
  cairo_set_line_width(cr_, line_width);
  cairo_move_to(cr_, x0, y0);
  cairo_line_to(cr_, x1, y1);
  cairo_stroke(cr_);
}

double Canvas::textWidth(const std::string& s, double size_px) {
  cairo_set_font_size(cr_, size_px);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, s.c_str(), &ext);
  return ext.x_advance;
}

void Canvas::text(double x, double y, const std::string& s, double size_px, Rgba c,
                  TextAlign align) {
  const double w = textWidth(s, size_px);
  if (align == TextAlign::kCenter) x -= w / 2;
  if (align == TextAlign::kRight) x -= w;
  setColour(c);
  cairo_move_to(cr_, x, y);
  cairo_show_text(cr_, s.c_str());
}

void Canvas::drawImage(const RgbaImage& img, double x, double y, double scale) {
  if (img.empty()) return;
  cairo_surface_t* src = cairo_image_surface_create(
      CAIRO_FORMAT_ARGB32, static_cast<int>(img.width()), static_cast<int>(img.height()));
  if (cairo_surface_status(src) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(src);
    throw std::runtime_error("Canvas::drawImage: cairo cannot allocate the source surface");
  }
  cairo_surface_flush(src);
  unsigned char* data = cairo_image_surface_get_data(src);
  const int stride = cairo_image_surface_get_stride(src);
  for (uint32_t row = 0; row < img.height(); ++row) {
    auto* out = reinterpret_cast<uint32_t*>(data + static_cast<std::ptrdiff_t>(row) * stride);
    for (uint32_t col = 0; col < img.width(); ++col) out[col] = toCairoPixel(img.at(col, row));
  }
  cairo_surface_mark_dirty(src);
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  cairo_scale(cr_, scale, scale);
  cairo_set_source_surface(cr_, src, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr_), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr_, 0, 0, img.width(), img.height());
  cairo_fill(cr_);
  cairo_restore(cr_);
  cairo_surface_destroy(src);
}

void Canvas::colourScale(double x, double y, double w, double h,
                         const std::function<Rgba(double)>& colour_at, double lo, double hi,
                         const std::string& label, int ticks, int decimals) {
  const int steps = std::max(2, static_cast<int>(h));
  for (int i = 0; i < steps; ++i) {
    // Row i from the top stands for the value at its centre.
    const double f = 1.0 - (i + 0.5) / steps;
    fillRect(x, y + h * i / steps, w, h / steps + 0.5, colour_at(lo + f * (hi - lo)));
  }
  const Rgba ink{0, 0, 0, 255};
  strokeRect(x, y, w, h, ink);
  ticks = std::max(2, ticks);
  char buf[64];
  for (int i = 0; i < ticks; ++i) {
    const double f = static_cast<double>(i) / (ticks - 1);
    const double ty = y + h - f * h;
    line(x + w, ty, x + w + 4, ty, ink);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, lo + f * (hi - lo));
    text(x + w + 6, ty + 4, buf, 11, ink);
  }
  text(x, y - 6, label, 12, ink);
}

void Canvas::scaleBar(double x, double y, double length_px, const std::string& label) {
  const Rgba ink{0, 0, 0, 255};
  fillRect(x, y, length_px, 4, ink);
  line(x, y - 4, x, y + 8, ink);
  line(x + length_px, y - 4, x + length_px, y + 8, ink);
  text(x + length_px / 2, y + 20, label, 12, ink, TextAlign::kCenter);
}

void Canvas::legendEntry(double x, double y, Rgba c, const std::string& label) {
  fillRect(x, y, 14, 14, c);
  strokeRect(x, y, 14, 14, Rgba{0, 0, 0, 255});
  text(x + 20, y + 12, label, 12, Rgba{0, 0, 0, 255});
}

RgbaImage Canvas::toImage() const {
  cairo_surface_flush(surface_);
  const unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  RgbaImage img(width_, height_);
  for (uint32_t row = 0; row < height_; ++row) {
    const auto* in =
        reinterpret_cast<const uint32_t*>(data + static_cast<std::ptrdiff_t>(row) * stride);
    for (uint32_t col = 0; col < width_; ++col) img.set(col, row, fromCairoPixel(in[col]));
  }
  return img;
}

}  // namespace octotrav::image
