#include "tactile_layer/PressureRenderer.h"

#include <cairo.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

#include "octree_trav/util/AtomicFile.h"

namespace octotrav::tactile {
namespace {

constexpr int kMargin = 50;      // around the drawing [px]
constexpr int kTitle = 40;       // title band above the drawing [px]
constexpr int kScaleBand = 130;  // colour scale band to the right [px]

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void setColour(cairo_t* cr, const std::array<uint8_t, 3>& c) {
  cairo_set_source_rgb(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool centre = false) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, s.c_str(), &ext);
  cairo_move_to(cr, centre ? x - ext.width / 2 - ext.x_bearing : x, y);
  cairo_show_text(cr, s.c_str());
}

std::string fmt(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// A tick label with as few decimals as it needs (at most 3): 1.25, 2.5, 5.
std::string tick(double v) {
  for (int d = 0; d < 3; ++d) {
    const double scale = std::pow(10.0, d);
    if (std::abs(std::round(v * scale) - v * scale) < 1e-9) return fmt(v, d);
  }
  return fmt(v, 3);
}

Status writeSurface(cairo_surface_t* s, const std::string& path) {
  cairo_surface_flush(s);
  return util::writeFileAtomically(path, "PNG", [s, &path](const std::string& temp) {
    const cairo_status_t st = cairo_surface_write_to_png(s, temp.c_str());
    if (st == CAIRO_STATUS_SUCCESS) return Status::ok();
    return Status::io("PressureRenderer: cannot write '" + path +
                      "': " + cairo_status_to_string(st));
  });
}

}  // namespace

std::array<uint8_t, 3> PressureRenderer::colour(double f) {
  static const double stops[5][3] = {
      {0, 0, 130}, {0, 120, 255}, {0, 200, 100}, {255, 210, 0}, {200, 0, 0}};
  if (!(f > 0.0)) f = 0.0;
  if (f > 1.0) f = 1.0;
  const double x = f * 4.0;
  const int k = std::min(3, static_cast<int>(x));
  const double t = x - k;
  std::array<uint8_t, 3> c{};
  for (int i = 0; i < 3; ++i)
    c[static_cast<std::size_t>(i)] =
        static_cast<uint8_t>(std::lround((1 - t) * stops[k][i] + t * stops[k + 1][i]));
  return c;
}

double PressureRenderer::niceScale(double max_kpa) {
  if (!(max_kpa > 0.0) || !std::isfinite(max_kpa)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(max_kpa)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (max_kpa <= m * p * (1 + 1e-12)) return m * p;
  return 10.0 * p;
}

RobotImageLayout PressureRenderer::robotLayout(const RobotPressure& robot, const Config& config) {
  RobotImageLayout L;
  L.px_per_m = config.px_per_m;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool first = true;
  for (const auto& p : robot.pads) {
    if (first) {
      x0 = p.place.x0, x1 = p.place.x1, y0 = p.place.y0, y1 = p.place.y1;
      first = false;
    }
    x0 = std::min(x0, p.place.x0), x1 = std::max(x1, p.place.x1);
    y0 = std::min(y0, p.place.y0), y1 = std::max(y1, p.place.y1);
  }
  L.x_max_m = x1;
  L.y_max_m = y1;
  L.left_px = kMargin;
  L.top_px = kMargin + kTitle;
  L.width = static_cast<int>(std::ceil((y1 - y0) * L.px_per_m)) + 2 * kMargin + kScaleBand;
  L.height = static_cast<int>(std::ceil((x1 - x0) * L.px_per_m)) + 2 * kMargin + kTitle;
  L.height = std::max(L.height, 360);
  L.scale_max_kpa =
      config.scale_max_kpa > 0 ? config.scale_max_kpa : niceScale(robot.maxPressure());
  return L;
}

Status PressureRenderer::writeRobotPng(const RobotPressure& robot, const std::string& path,
                                       const Config& config) {
  if (robot.pads.empty()) return Status::invalid("PressureRenderer: no pad to draw");
  const RobotImageLayout L = robotLayout(robot, config);
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, L.width, L.height),
                     cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    return Status::io("PressureRenderer: cannot create a " + std::to_string(L.width) + " x " +
                      std::to_string(L.height) + " image");
  ContextPtr ctx(cairo_create(surface.get()), cairo_destroy);
  cairo_t* cr = ctx.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  // Cells without anti-aliasing, so each node's square has exactly its colour.
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  for (const auto& p : robot.pads) {
    const double hx = 0.5 * p.pad.geometry.pitchX() / p.refined.subdivisions;
    const double hy = 0.5 * p.pad.geometry.pitchY() / p.refined.subdivisions;
    for (int i = 0; i < p.refined.rows; ++i) {
      for (int j = 0; j < p.refined.cols; ++j) {
        const double x = p.nodeX(i), y = p.nodeY(j);
        const double u0 = L.u(y + hy), u1 = L.u(y - hy), v0 = L.v(x + hx), v1 = L.v(x - hx);
        setColour(cr, colour(p.refined.at(i, j) / L.scale_max_kpa));
        cairo_rectangle(cr, std::floor(u0), std::floor(v0), std::ceil(u1) - std::floor(u0),
                        std::ceil(v1) - std::floor(v0));
        cairo_fill(cr);
      }
    }
  }
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
  for (const auto& p : robot.pads) {
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 1.0);
    const double u0 = L.u(p.place.y1), v0 = L.v(p.place.x1);
    cairo_rectangle(cr, u0 - 1, v0 - 1, (p.place.y1 - p.place.y0) * L.px_per_m + 2,
                    (p.place.x1 - p.place.x0) * L.px_per_m + 2);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, L.u(0.5 * (p.place.y0 + p.place.y1)), v0 - 6, p.pad.name, 12, true);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, kMargin, 28,
       std::string("tactile pressure (") + interpolationMethodName(robot.method) + "), max " +
           fmt(robot.maxPressure(), 2) + " kPa, front up",
       16);

  // Colour scale with ticks and unit.
  const double bar_x = L.width - kScaleBand + 30, bar_w = 22;
  const double bar_top = L.top_px, bar_h = L.height - L.top_px - kMargin;
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  for (int k = 0; k < static_cast<int>(bar_h); ++k) {
    setColour(cr, colour(1.0 - k / bar_h));
    cairo_rectangle(cr, bar_x, bar_top + k, bar_w, 1);
    cairo_fill(cr);
  }
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, bar_x, bar_top, bar_w, bar_h);
  cairo_stroke(cr);
  for (int k = 0; k <= 4; ++k) {
    const double y = bar_top + bar_h * (1.0 - k / 4.0);
    cairo_move_to(cr, bar_x + bar_w, y);
    cairo_line_to(cr, bar_x + bar_w + 5, y);
    cairo_stroke(cr);
    text(cr, bar_x + bar_w + 8, y + 4, tick(L.scale_max_kpa * k / 4.0), 11);
  }
  text(cr, bar_x - 10, bar_top - 10, "pressure [kPa]", 12);
  return writeSurface(surface.get(), path);
}

Status PressureRenderer::writeProfilePng(const ProfileSection& profile, const std::string& path) {
  const int W = kProfileWidth, H = kProfileHeight;
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H), cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    return Status::io("PressureRenderer: cannot create the profile image");
  ContextPtr ctx(cairo_create(surface.get()), cairo_destroy);
  cairo_t* cr = ctx.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, pmax = 0.0;
  for (const SideProfile* s : {&profile.left, &profile.right}) {
    for (std::size_t k = 0; k < s->x_m.size(); ++k) {
      x0 = std::min(x0, s->x_m[k]);
      x1 = std::max(x1, s->x_m[k]);
      pmax = std::max(pmax, s->max_kpa[k]);
    }
  }
  if (!(x1 > x0)) x0 = -0.5, x1 = 0.5;
  const double top = niceScale(pmax);
  const double L = 80, R = W - 40, T = 60, B = H - 70;
  auto px = [&](double x) { return L + (x - x0) / (x1 - x0) * (R - L); };
  auto py = [&](double p) { return B - p / top * (B - T); };

  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, L, T, R - L, B - T);
  cairo_stroke(cr);
  for (int k = 0; k <= 5; ++k) {
    const double p = top * k / 5.0, y = py(p);
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, L, y);
    cairo_line_to(cr, R, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, L - 45, y + 4, tick(p), 11);
    const double x = x0 + (x1 - x0) * k / 5.0;
    text(cr, px(x), B + 18, fmt(x, 2), 11, true);
  }
  text(cr, (L + R) / 2, H - 25, "position along the robot, back to front [m]", 13, true);
  cairo_save(cr);
  cairo_translate(cr, 22, (T + B) / 2);
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, "pressure [kPa]", 13, true);
  cairo_restore(cr);
  text(cr, L, 30, "tactile profile section: maximum and mean pressure per side", 16);

  struct Line {
    const SideProfile* side;
    bool max;
    double r, g, b;
    bool dashed;
    const char* label;
  };
  const Line lines[] = {{&profile.left, true, 0.80, 0.10, 0.10, false, "left max"},
                        {&profile.left, false, 0.80, 0.10, 0.10, true, "left mean"},
                        {&profile.right, true, 0.10, 0.25, 0.80, false, "right max"},
                        {&profile.right, false, 0.10, 0.25, 0.80, true, "right mean"}};
  int legend = 0;
  for (const auto& l : lines) {
    cairo_set_source_rgb(cr, l.r, l.g, l.b);
    cairo_set_line_width(cr, 2.0);
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, l.dashed ? 2 : 0, 0);
    const auto& v = l.max ? l.side->max_kpa : l.side->avg_kpa;
    for (std::size_t k = 0; k < v.size(); ++k) {
      // A new segment where the pads change: the gaps between pads are not interpolated.
      const bool cont = k > 0 && l.side->segment[k] == l.side->segment[k - 1];
      if (cont)
        cairo_line_to(cr, px(l.side->x_m[k]), py(v[k]));
      else
        cairo_move_to(cr, px(l.side->x_m[k]), py(v[k]));
    }
    cairo_stroke(cr);
    const double ly = T + 18 + 18 * legend++;
    cairo_move_to(cr, R - 150, ly - 4);
    cairo_line_to(cr, R - 120, ly - 4);
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, R - 112, ly, l.label, 12);
  }
  return writeSurface(surface.get(), path);
}

}  // namespace octotrav::tactile
