#include "scenarios/WorldGenerator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "scenarios/SceneYamlWriter.h"

namespace octotrav::scenarios {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Nothing but the beam drawn high enough to pass under comes closer to the path than this: the
// footprint radius (0.35 m), the hazard band around an obstacle (another 0.35 m) and a margin,
// so that every cell the robot drives over stays traversable.
constexpr double kKeepOut = 0.9;
// Obstacles are centred within this of the path, inside the 5 m score band.
constexpr double kInReach = 4.5;
constexpr double kFloorBottom = -3.5;  // the floor is a block: pits and holes get walls
constexpr double kSpeed = 2.0;         // m/s: 215-311 scans a world (seeds 1-50)
constexpr int kPlacementTries = 400;

// Millimetres: every length in the file is one, and dependent positions are sums of them.
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }
std::string num(double v) { return SceneYamlWriter::num(v); }

struct Rect {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool overlaps(const Rect& o, double gap) const {
    return x0 - gap < o.x1 && o.x0 - gap < x1 && y0 - gap < o.y1 && o.y0 - gap < y1;
  }
  double cx() const { return 0.5 * (x0 + x1); }
  double cy() const { return 0.5 * (y0 + y1); }
};

struct Waypoint3 {
  double x, y, z;
};

double segmentDistance(double px, double py, const Waypoint3& a, const Waypoint3& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((px - a.x) * dx + (py - a.y) * dy) / len2, 0.0, 1.0) : 0;
  return std::hypot(px - a.x - t * dx, py - a.y - t * dy);
}

double pointDistance(double px, double py, const std::vector<Waypoint3>& path) {
  double best = 1e300;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    best = std::min(best, segmentDistance(px, py, path[k], path[k + 1]));
  }
  return best;
}

// Distance from a rectangle to the path, from points along its edges and inside (the path is
// straight segments, so a fine enough sampling bounds it to a few centimetres).
double rectDistance(const Rect& r, const std::vector<Waypoint3>& path) {
  double best = 1e300;
  const int n = 12;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      best = std::min(
          best, pointDistance(r.x0 + (r.x1 - r.x0) * i / n, r.y0 + (r.y1 - r.y0) * j / n, path));
    }
  }
  return best;
}

class Draw {
 public:
  explicit Draw(uint32_t seed) : rng_(seed) {}
  double uni(double a, double b) {
    return a + (b - a) * (static_cast<double>(rng_()) / 4294967296.0);
  }
  /// Millimetres in [a, b).
  double len(double a, double b) { return mm(uni(a, b)); }
  int integer(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(rng_() % static_cast<uint32_t>(hi - lo + 1));
  }
  bool coin() { return (rng_() & 1u) != 0; }
  uint32_t word() { return rng_(); }

 private:
  std::mt19937 rng_;
};

std::string box(double x0, double y0, double z0, double x1, double y1, double z1,
                const char* surface) {
  return "box: {min: " + SceneYamlWriter::list({x0, y0, z0}) +
         ", max: " + SceneYamlWriter::list({x1, y1, z1}) + ", surface: " + surface + "}";
}

std::string slab(const Rect& r, double top, double thickness, const char* surface,
                 const std::vector<Rect>& holes = {}) {
  std::string s = "slab: {x: " + SceneYamlWriter::list({r.x0, r.x1}) +
                  ", y: " + SceneYamlWriter::list({r.y0, r.y1}) + ", top: " + num(top) +
                  ", thickness: " + num(thickness) + ", surface: " + surface;
  if (!holes.empty()) {
    s += ", holes: [";
    for (std::size_t i = 0; i < holes.size(); ++i) {
      s += (i ? ", {x: " : "{x: ") + SceneYamlWriter::list({holes[i].x0, holes[i].x1}) +
           ", y: " + SceneYamlWriter::list({holes[i].y0, holes[i].y1}) + "}";
    }
    s += "]";
  }
  return s + "}";
}

std::string ramp(double fx, double fy, double fz, double length, double width, double angle_deg,
                 double yaw_deg) {
  return "ramp: {foot: " + SceneYamlWriter::list({fx, fy, fz}) + ", length: " + num(length) +
         ", width: " + num(width) + ", angle_deg: " + num(angle_deg) +
         ", yaw_deg: " + num(yaw_deg) + "}";
}

std::string stairs(double fx, double fy, double fz, int steps, double rise, double run,
                   double width, double yaw_deg) {
  return "stairs: {foot: " + SceneYamlWriter::list({fx, fy, fz}) +
         ", steps: " + std::to_string(steps) + ", rise: " + num(rise) + ", run: " + num(run) +
         ", width: " + num(width) + ", yaw_deg: " + num(yaw_deg) + "}";
}

// A ramp's length for a rise at an angle given in millidegrees' precision.
double rampLength(double rise, double angle_deg) { return mm(rise / std::tan(angle_deg * kDeg)); }

// The angle of a ramp of `rise` between `lo_deg` and 25 deg, no longer than `max_len`.
double rampAngle(Draw& g, double rise, double max_len) {
  const double lo = std::max(5.0, std::atan(rise / max_len) / kDeg);
  return std::round(g.uni(lo, 25.0) * 1000.0) / 1000.0;
}

// The world as drawn: solids as scene file items, the path, and a line of what was drawn.
struct Drawn {
  std::vector<std::string> solids;
  std::vector<Waypoint3> path;
  double deck_height = 0;
  std::string summary;
};

class WorldDraw {
 public:
  explicit WorldDraw(uint32_t seed) : g_(seed), seed_(seed) {}

  Drawn run() {
    drawStructure();
    drawFeatures();
    Drawn d;
    d.solids = std::move(solids_);
    d.path = path_;
    d.deck_height = H_;
    d.summary = summary_;
    return d;
  }

 private:
  // A free rectangle of sx by sy on the floor, `gap` from everything placed, at least
  // kKeepOut from the path and centred within kInReach of it.
  bool place(double sx, double sy, double gap, Rect& out) {
    for (int i = 0; i < kPlacementTries; ++i) {
      Rect r;
      r.x0 = g_.len(0.6, floor_.x1 - 0.6 - sx);
      r.y0 = g_.len(0.6, floor_.y1 - 0.6 - sy);
      r.x1 = mm(r.x0 + sx);
      r.y1 = mm(r.y0 + sy);
      if (std::any_of(taken_.begin(), taken_.end(),
                      [&](const Rect& t) { return r.overlaps(t, gap); })) {
        continue;
      }
      if (pointDistance(r.cx(), r.cy(), path_) > kInReach) continue;
      if (rectDistance(r, path_) < kKeepOut) continue;
      taken_.push_back(r);
      out = r;
      return true;
    }
    return false;
  }

  void drawStructure() {
    // Levels. The flight of stairs to the deck fixes the deck's height: a whole number of
    // risers of 0.12-0.2 m on treads of 0.25-0.35 m, the flight at most 7 m long.
    const double run_s = g_.len(0.25, 0.35);
    const double h0 = g_.uni(2.0, 4.0);
    const double rise_lo = std::max(0.12, h0 * run_s / 7.0);
    int n_s = std::max(1, static_cast<int>(std::lround(h0 / g_.uni(rise_lo, 0.2))));
    double rise_s = mm(h0 / n_s);
    while (rise_s > 0.2) rise_s = mm(h0 / ++n_s);
    while (rise_s < 0.12 && n_s > 1) rise_s = mm(h0 / --n_s);
    H_ = mm(n_s * rise_s);
    const double t_concrete = g_.len(0.05, 0.5), t_steel = g_.len(0.03, 0.08);
    const double a_up = rampAngle(g_, H_, 9.0), a_down = rampAngle(g_, H_, 9.0);
    const double l_up = rampLength(H_, a_up), l_down = rampLength(H_, a_down);
    const double w_up = g_.len(2.2, 3.0), w_down = g_.len(2.2, 3.0);
    const double deck_w = g_.len(5.5, 7.0), deck_a = g_.len(4.0, 6.0), deck_b = g_.len(3.0, 5.0);
    const double w_s = g_.len(1.0, 1.3);
    const double r_pillar = g_.len(0.15, 0.25);
    // The platform with a drop edge, and its ramp.
    const double p = g_.len(0.3, 1.0);
    const double a_p = rampAngle(g_, p, 5.0);
    const double l_p = rampLength(p, a_p);
    const double w_p = g_.len(2.2, 2.6), plat_x = g_.len(3.2, 4.2), plat_y = g_.len(2.8, 3.6);
    const double wall_h = g_.len(1.0, 2.5);

    // Positions, west to east: start, ramp up, deck A (concrete), deck B (steel), ramp down;
    // south of the decks the platform; the flight of stairs beside the ramp up.
    const double yp0 = 1.0, yp1 = mm(yp0 + plat_y);
    S_ = mm(yp1 + l_p + 2.0);                   // the decks' south edge
    const double y_up = mm(S_ + deck_w - 1.8);  // the line driven on the decks
    y_lane_ = mm(S_ + 1.1);                     // the lane driven back under the decks
    xa0_ = mm(std::max(l_up, n_s * run_s) + 3.2);
    xa1_ = mm(xa0_ + deck_a);
    xb1_ = mm(xa1_ + deck_b);
    const double x_e = mm(xb1_ + l_down);
    floor_ = {0.0, mm(x_e + 1.5 + g_.uni(3.0, 4.5)), 0.0, mm(S_ + deck_w + 2.0)};
    x_c_ = mm(xa0_ + 1.0);  // where the robot leaves the lane for the platform

    path_ = {{mm(xa0_ - l_up - 2.0), y_up, 0.0},
             {mm(xa0_ - l_up), y_up, 0.0},
             {xa0_, y_up, H_},
             {xb1_, y_up, H_},
             {x_e, y_up, 0.0},
             {mm(x_e + 1.5), y_up, 0.0},
             {mm(x_e + 1.5), y_lane_, 0.0},
             {x_c_, y_lane_, 0.0},
             {x_c_, mm(yp1 + l_p), 0.0},
             {x_c_, yp1, p},
             {x_c_, mm(yp0 + 1.3), p}};

    // The decks, with a hole each away from the line driven.
    auto deck_hole = [&](double x0, double x1) {
      const double hx = g_.len(0.2, 1.5), hy = g_.len(0.2, 1.5);
      Rect h;
      h.x0 = g_.len(x0 + 0.4, x1 - 0.4 - hx);
      h.y0 = g_.len(S_ + 0.4, y_up - kKeepOut - hy);
      h.x1 = mm(h.x0 + hx);
      h.y1 = mm(h.y0 + hy);
      return h;
    };
    const Rect hole_a = deck_hole(xa0_, xa1_), hole_b = deck_hole(xa1_, xb1_);
    decks_ = {xa0_, xb1_, S_, mm(S_ + deck_w)};
    solids_.push_back(slab({xa0_, xa1_, S_, decks_.y1}, H_, t_concrete, "deck", {hole_a}));
    solids_.push_back(slab({xa1_, xb1_, S_, decks_.y1}, H_, t_steel, "deck", {hole_b}));
    // Pillars: none within reach of the lane or of where the robot leaves it.
    const double ys = mm(S_ + 0.2), yn = mm(decks_.y1 - 0.4);
    const std::vector<std::pair<double, double>> pillars = {{mm(xa0_ + 2.2), H_ - t_concrete},
                                                            {mm(xa1_ - 0.5), H_ - t_concrete},
                                                            {mm(xa1_ + 0.5), H_ - t_steel},
                                                            {mm(xb1_ - 0.5), H_ - t_steel}};
    for (const auto& [x, top] : pillars) {
      for (double y : {ys, yn}) {
        solids_.push_back("cylinder: {centre: " + SceneYamlWriter::list({x, y}) + ", radius: " +
                          num(r_pillar) + ", z: " + SceneYamlWriter::list({0.0, top}) + "}");
        pillar_x_.push_back(x);
      }
    }
    solids_.push_back(ramp(mm(xa0_ - l_up), y_up, 0.0, l_up, w_up, a_up, 0.0));
    solids_.push_back(ramp(x_e, y_up, 0.0, l_down, w_down, a_down, 180.0));
    // The flight of stairs up to deck A, beside the ramp, south of it.
    const double y_s = mm(S_ + 0.3 + 0.5 * w_s);
    solids_.push_back(stairs(mm(xa0_ - n_s * run_s), y_s, 0.0, n_s, rise_s, run_s, w_s, 0.0));
    // The platform and its ramp, rising south from the lane.
    const Rect plat{mm(x_c_ - 0.5 * plat_x), mm(x_c_ + 0.5 * plat_x), yp0, yp1};
    solids_.push_back(box(plat.x0, plat.y0, 0.0, plat.x1, plat.y1, p, "floor"));
    solids_.push_back(ramp(x_c_, mm(yp1 + l_p), 0.0, l_p, w_p, a_p, -90.0));
    // Perimeter walls.
    const Rect& f = floor_;
    solids_.push_back(box(f.x0, f.y0, 0.0, f.x1, 0.2, wall_h, "other"));
    solids_.push_back(box(f.x0, mm(f.y1 - 0.2), 0.0, f.x1, f.y1, wall_h, "other"));
    solids_.push_back(box(f.x0, f.y0, 0.0, 0.2, f.y1, wall_h, "other"));
    solids_.push_back(box(mm(f.x1 - 0.2), f.y0, 0.0, f.x1, f.y1, wall_h, "other"));

    // What the features may not overlap: the decks' floor, ramps, stairs, the platform.
    taken_.push_back({decks_.x0 - 0.3, decks_.x1 + 0.3, decks_.y0 - 0.3, decks_.y1});
    taken_.push_back({mm(xa0_ - l_up), xa0_, y_up - 0.5 * w_up, y_up + 0.5 * w_up});
    taken_.push_back({xb1_, x_e, y_up - 0.5 * w_down, y_up + 0.5 * w_down});
    taken_.push_back({mm(xa0_ - n_s * run_s), xa0_, S_ + 0.3, S_ + 0.3 + w_s});
    taken_.push_back({plat.x0, plat.x1, plat.y0, mm(yp1 + l_p)});

    char b[512];
    std::snprintf(b, sizeof(b),
                  "decks at %.3f m (concrete %.3f m, steel %.3f m thick), ramps %.3f and %.3f "
                  "deg, %d stairs of %.3f x %.3f m, platform %.3f m by a %.3f deg ramp, "
                  "walls %.3f m",
                  H_, t_concrete, t_steel, a_up, a_down, n_s, rise_s, run_s, p, a_p, wall_h);
    summary_ = b;
  }

  void drawFeatures() {
    std::vector<Rect> floor_holes;
    std::vector<std::string> below;  // what fills the floor block under its holes
    char b[256];
    std::string extra;

    // The pit, with a flight of stairs down into it.
    {
      const double rise = g_.len(0.12, 0.2), run = g_.len(0.25, 0.35);
      int n = g_.integer(2, 8);
      while (n * rise < 0.3) ++n;
      const double depth = mm(n * rise);
      const double len = mm(n * run + g_.uni(1.0, 1.5)), wid = g_.len(2.0, 2.8);
      const double w = g_.len(1.0, std::min(1.4, wid - 0.6));
      Rect pit;
      if (place(len, wid, 0.6, pit)) {
        floor_holes.push_back(pit);
        below.push_back(slab(pit, -depth, -kFloorBottom - depth, "floor"));
        solids_.push_back(
            stairs(mm(pit.x0 + n * run), mm(pit.cy()), -depth, n, rise, run, w, 180.0));
        std::snprintf(b, sizeof(b), ", pit %.3f m deep with %d stairs down", depth, n);
        extra += b;
      }
    }
    // Rubble.
    {
      // Placed early and made smaller where a crowded world has no room: every world has it.
      double s = g_.len(2.0, 3.0);
      Rect r;
      bool placed = false;
      for (; !placed && s >= 1.0; s = mm(0.8 * s)) placed = place(s, s, 0.6, r);
      if (placed) {
        solids_.push_back("rubble: {min: " + SceneYamlWriter::list({r.x0, r.y0}) +
                          ", max: " + SceneYamlWriter::list({r.x1, r.y1}) +
                          ", z: 0.000, count: " + std::to_string(g_.integer(15, 25)) +
                          ", seed: " + std::to_string(g_.word() % 2147483647u) +
                          ", size_min: [0.100, 0.100, 0.100], size_max: [0.350, 0.350, 0.300]}");
        extra += ", rubble";
      }
    }
    // Holes in the floor, each a drop of 0.3-3 m.
    for (int i = 0; i < 2; ++i) {
      const double hx = g_.len(0.2, 1.5), hy = g_.len(0.2, 1.5), depth = g_.len(0.3, 3.0);
      Rect h;
      if (!place(hx, hy, 0.6, h)) continue;
      floor_holes.push_back(h);
      below.push_back(slab(h, -depth, -kFloorBottom - depth, "floor"));
      std::snprintf(b, sizeof(b), ", floor hole %.3f x %.3f m, %.3f m deep", hx, hy, depth);
      extra += b;
    }
    // Tables on legs, 0.2-0.8 m free under them.
    for (int i = 0; i < 2; ++i) {
      const double sx = g_.len(0.8, 1.6), sy = g_.len(0.6, 1.0);
      const double free = g_.len(0.2, 0.8), th = g_.len(0.03, 0.05);
      Rect t;
      if (!place(sx, sy, 0.6, t)) continue;
      solids_.push_back("table: {x: " + SceneYamlWriter::list({t.x0, t.x1}) +
                        ", y: " + SceneYamlWriter::list({t.y0, t.y1}) + ", top: " + num(free + th) +
                        ", thickness: " + num(th) + ", leg: 0.1}");
      std::snprintf(b, sizeof(b), ", table %.3f m free under", free);
      extra += b;
    }
    // Kerbs of 0.05-0.3 m.
    for (int i = 0; i < 2; ++i) {
      const double l = g_.len(1.5, 3.5), w = g_.len(0.15, 0.3), h = g_.len(0.05, 0.3);
      const bool along_x = g_.coin();
      Rect k;
      if (!place(along_x ? l : w, along_x ? w : l, 0.6, k)) continue;
      solids_.push_back(box(k.x0, k.y0, 0.0, k.x1, k.y1, h, "other"));
      std::snprintf(b, sizeof(b), ", kerb %.3f m", h);
      extra += b;
    }
    // A beam on two posts, 0.2-0.8 m free under it: across the lane under the decks when the
    // robot fits under it (clearance 0.5 m), else beside the path.
    {
      const double free = g_.len(0.2, 0.8), w = g_.len(0.15, 0.3), h = g_.len(0.1, 0.3);
      const double l = g_.len(2.6, 3.5);
      Rect beam;
      bool placed = false;
      if (free >= 0.6) {
        for (int i = 0; i < kPlacementTries && !placed; ++i) {
          const double x = g_.len(xa0_ + 2.8, xb1_ - 0.8);
          const bool clear = std::none_of(pillar_x_.begin(), pillar_x_.end(),
                                          [&](double px) { return std::abs(px - x) < 0.8; });
          if (!clear) continue;
          beam = {mm(x - 0.5 * w), mm(x - 0.5 * w + w), mm(y_lane_ - 0.5 * l),
                  mm(y_lane_ - 0.5 * l + l)};
          placed = true;
        }
      } else {
        placed = place(l, w, 0.6, beam);
      }
      if (placed && free >= 0.6) taken_.push_back(beam);
      if (placed) {
        const bool along_x = beam.x1 - beam.x0 > beam.y1 - beam.y0;
        solids_.push_back(box(beam.x0, beam.y0, free, beam.x1, beam.y1, mm(free + h), "other"));
        // Posts of 0.15 m at the ends, under the beam.
        for (int e = 0; e < 2; ++e) {
          const double px = along_x ? (e ? beam.x1 - 0.15 : beam.x0) : beam.x0;
          const double py = along_x ? beam.y0 : (e ? beam.y1 - 0.15 : beam.y0);
          solids_.push_back(box(mm(px), mm(py), 0.0, mm(px + (along_x ? 0.15 : w)),
                                mm(py + (along_x ? w : 0.15)), free, "other"));
        }
        std::snprintf(b, sizeof(b), ", beam %.3f m free under%s", free,
                      free >= 0.6 ? " across the lane" : "");
        extra += b;
      }
    }
    // Walls inside.
    for (int i = 0; i < 2; ++i) {
      const double l = g_.len(2.0, 4.0), h = g_.len(1.0, 2.5);
      const bool along_x = g_.coin();
      Rect w;
      if (!place(along_x ? l : 0.2, along_x ? 0.2 : l, 0.6, w)) continue;
      solids_.push_back(box(w.x0, w.y0, 0.0, w.x1, w.y1, h, "other"));
      extra += ", wall";
    }
    // The floor last: a block with the pit and the holes through it, their bottoms under them.
    solids_.insert(solids_.begin(), slab(floor_, 0.0, -kFloorBottom, "floor", floor_holes));
    solids_.insert(solids_.begin() + 1, below.begin(), below.end());
    summary_ += extra;
  }

  Draw g_;
  uint32_t seed_;
  double H_ = 0, S_ = 0, y_lane_ = 0, xa0_ = 0, xa1_ = 0, xb1_ = 0, x_c_ = 0;
  Rect floor_, decks_;
  std::vector<Waypoint3> path_;
  std::vector<Rect> taken_;
  std::vector<double> pillar_x_;
  std::vector<std::string> solids_;
  std::string summary_;
};

std::string sceneYaml(uint32_t seed, const Drawn& w, bool coarse) {
  SceneYamlWriter y;
  y.comment("Generated world " + std::to_string(seed) + " (octotrav scenario generate --seed " +
            std::to_string(seed) + "), " +
            (coarse ? std::string("at 0.1 m") : std::string("at the robot config's resolution")) +
            ". The robot drives up a ramp onto the concrete deck, along it and the steel deck,");
  y.comment("down the other ramp, back under the decks and up onto the platform. Drawn: " +
            w.summary + ".");
  y.comment("Every part of it is drawn from the seed: docs/scenarios.md, \"Generated worlds\".");
  y.key("description", "generated world " + std::to_string(seed));
  y.key("kind", "generated");
  if (coarse) y.key("resolution_m", "0.1");
  y.key("score_radius_m", "5.0");
  y.key("sensor", "{range_noise_m: 0.03, seed: " + std::to_string(seed % 2147483647u) + "}");
  y.beginList("levels");
  y.item("{name: floor, z_max: 1.5, height: 0.0}");
  y.item("{name: deck, z_min: 1.5, height: " + num(w.deck_height) + "}");
  y.beginList("path");
  for (std::size_t i = 0; i < w.path.size(); ++i) {
    y.item("{x: " + num(w.path[i].x) + ", y: " + num(w.path[i].y) + ", z: " + num(w.path[i].z) +
           (i == 0 ? ", speed: " + num(kSpeed) : std::string()) + "}");
  }
  y.beginList("solids");
  for (const std::string& s : w.solids) y.item(s);
  return y.text();
}

}  // namespace

std::vector<GeneratedSceneFile> generateWorld(uint32_t seed) {
  const Drawn w = WorldDraw(seed).run();
  const std::string stem = "world_" + std::to_string(seed);
  return {{stem + ".yaml", sceneYaml(seed, w, false)},
          {stem + "_res010.yaml", sceneYaml(seed, w, true)}};
}

}  // namespace octotrav::scenarios
