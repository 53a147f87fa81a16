#include "scenarios/SceneLoader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "scenarios/ConvexSolid.h"
#include "scenarios/CylinderSolid.h"

namespace octotrav::scenarios {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr int kMaxSolids = 2000000;  // a guard against a typo that asks for a billion boxes

// Thrown inside the loader only; loadScene turns it into a Status.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Reader {
 public:
  explicit Reader(std::string where) : where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw SceneError(where_ + ": '" + key + "' " + what);
  }
  double number(const YAML::Node& n, const std::string& key) const {
    if (!n || !n.IsScalar()) fail(key, "is missing or not a number");
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(key, "is not finite");
      return v;
    } catch (const YAML::Exception&) {
      fail(key, "is not a number: '" + n.Scalar() + "'");
    }
  }
  double number(const YAML::Node& parent, const std::string& key, double fallback) const {
    const YAML::Node n = parent[key];
    return n ? number(n, key) : fallback;
  }
  double positive(const YAML::Node& parent, const std::string& key) const {
    const double v = number(parent[key], key);
    if (!(v > 0)) fail(key, "must be positive");
    return v;
  }
  double positive(const YAML::Node& parent, const std::string& key, double fallback) const {
    if (!parent[key]) return fallback;
    return positive(parent, key);
  }
  int integer(const YAML::Node& parent, const std::string& key, int fallback, int lo,
              int hi) const {
    const YAML::Node n = parent[key];
    if (!n) return fallback;
    const double v = number(n, key);
    if (v != std::floor(v) || v < lo || v > hi) {
      fail(key,
           "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return static_cast<int>(v);
  }
  bool boolean(const YAML::Node& parent, const std::string& key, bool fallback) const {
    const YAML::Node n = parent[key];
    if (!n) return fallback;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "is not true or false");
    }
  }
  std::string text(const YAML::Node& parent, const std::string& key,
                   const std::string& fallback) const {
    const YAML::Node n = parent[key];
    if (!n) return fallback;
    if (!n.IsScalar()) fail(key, "is not a string");
    return n.Scalar();
  }
  Eigen::VectorXd vec(const YAML::Node& parent, const std::string& key, int size) const {
    const YAML::Node n = parent[key];
    if (!n || !n.IsSequence() || static_cast<int>(n.size()) != size) {
      fail(key, "must be a list of " + std::to_string(size) + " numbers");
    }
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) v[i] = number(n[i], key);
    return v;
  }

 private:
  std::string where_;
};

void addBox(std::vector<std::unique_ptr<Solid>>& out, const Eigen::Vector3d& lo,
            const Eigen::Vector3d& hi) {
  out.push_back(std::make_unique<ConvexSolid>(ConvexSolid::box(0.5 * (lo + hi), hi - lo, 0.0)));
}

void readBox(const Reader& r, const YAML::Node& n, std::vector<std::unique_ptr<Solid>>& out) {
  if (n["min"]) {
    const Eigen::Vector3d lo = r.vec(n, "min", 3), hi = r.vec(n, "max", 3);
    if ((hi.array() <= lo.array()).any()) r.fail("box.max", "must exceed box.min on every axis");
    addBox(out, lo, hi);
    return;
  }
  const Eigen::Vector3d c = r.vec(n, "centre", 3), size = r.vec(n, "size", 3);
  if ((size.array() <= 0).any()) r.fail("box.size", "must be positive on every axis");
  out.push_back(std::make_unique<ConvexSolid>(
      ConvexSolid::box(c, size, r.number(n, "yaw_deg", 0.0) * kDegToRad)));
}

// A slab, optionally with rectangular holes through it: cut into the boxes of the grid the
// slab's and the holes' edges make, less those inside a hole, each row's runs joined.
void readSlab(const Reader& r, const YAML::Node& n, std::vector<std::unique_ptr<Solid>>& out) {
  const Eigen::Vector2d x = r.vec(n, "x", 2), y = r.vec(n, "y", 2);
  const double top = r.number(n["top"], "slab.top");
  const double thick = r.positive(n, "thickness");
  if (x[1] <= x[0] || y[1] <= y[0]) r.fail("slab.x/y", "must be [low, high] ranges");
  std::vector<Eigen::Vector4d> holes;  // x0, x1, y0, y1
  if (const YAML::Node hn = n["holes"]) {
    if (!hn.IsSequence()) r.fail("slab.holes", "must be a list of {x: [x0, x1], y: [y0, y1]}");
    for (const auto& h : hn) {
      const Eigen::Vector2d hx = r.vec(h, "x", 2), hy = r.vec(h, "y", 2);
      if (hx[1] <= hx[0] || hy[1] <= hy[0]) r.fail("slab.holes.x/y", "must be [low, high] ranges");
      if (hx[0] <= x[0] || hx[1] >= x[1] || hy[0] <= y[0] || hy[1] >= y[1]) {
        r.fail("slab.holes", "must lie inside the slab (a hole at the edge is a smaller slab)");
      }
      holes.emplace_back(hx[0], hx[1], hy[0], hy[1]);
    }
  }
  std::vector<double> xs = {x[0], x[1]}, ys = {y[0], y[1]};
  for (const auto& h : holes) {
    xs.insert(xs.end(), {h[0], h[1]});
    ys.insert(ys.end(), {h[2], h[3]});
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  auto in_hole = [&](double cx, double cy) {
    for (const auto& h : holes) {
      if (cx > h[0] && cx < h[1] && cy > h[2] && cy < h[3]) return true;
    }
    return false;
  };
  for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
    const double cy = 0.5 * (ys[j] + ys[j + 1]);
    std::size_t i = 0;
    while (i + 1 < xs.size()) {
      if (in_hole(0.5 * (xs[i] + xs[i + 1]), cy)) {
        ++i;
        continue;
      }
      std::size_t k = i + 1;
      while (k + 1 < xs.size() && !in_hole(0.5 * (xs[k] + xs[k + 1]), cy)) ++k;
      addBox(out, Eigen::Vector3d(xs[i], ys[j], top - thick),
             Eigen::Vector3d(xs[k], ys[j + 1], top));
      i = k;
    }
  }
}

// A table: a top slab on four square legs standing on `base`.
void readTable(const Reader& r, const YAML::Node& n, std::vector<std::unique_ptr<Solid>>& out) {
  const Eigen::Vector2d x = r.vec(n, "x", 2), y = r.vec(n, "y", 2);
  const double top = r.number(n["top"], "table.top");
  const double thick = r.positive(n, "thickness");
  const double base = r.number(n, "base", 0.0);
  const double leg = r.positive(n, "leg", 0.1);
  if (x[1] - x[0] < 2 * leg || y[1] - y[0] < 2 * leg) {
    r.fail("table.x/y", "must be [low, high] ranges wider than two legs");
  }
  if (!(top - thick > base)) r.fail("table.top", "must be above base + thickness");
  addBox(out, Eigen::Vector3d(x[0], y[0], top - thick), Eigen::Vector3d(x[1], y[1], top));
  for (int c = 0; c < 4; ++c) {
    const double lx = (c & 1) ? x[1] - leg : x[0], ly = (c & 2) ? y[1] - leg : y[0];
    addBox(out, Eigen::Vector3d(lx, ly, base), Eigen::Vector3d(lx + leg, ly + leg, top - thick));
  }
}

void readRamp(const Reader& r, const YAML::Node& n, std::vector<std::unique_ptr<Solid>>& out) {
  const Eigen::Vector3d foot = r.vec(n, "foot", 3);
  const double angle = r.number(n["angle_deg"], "ramp.angle_deg");
  if (!(angle > 0 && angle < 80)) r.fail("ramp.angle_deg", "must be in (0, 80)");
  out.push_back(std::make_unique<ConvexSolid>(
      ConvexSolid::wedge(foot, r.positive(n, "length"), r.positive(n, "width"), angle * kDegToRad,
                         r.number(n, "yaw_deg", 0.0) * kDegToRad)));
}

void readStairs(const Reader& r, const YAML::Node& n, std::vector<std::unique_ptr<Solid>>& out) {
  const Eigen::Vector3d foot = r.vec(n, "foot", 3);
  const int steps = r.integer(n, "steps", 0, 1, 200);
  if (steps == 0) r.fail("stairs.steps", "is missing");
  const double rise = r.positive(n, "rise"), run = r.positive(n, "run");
  const double width = r.positive(n, "width");
  const double yaw = r.number(n, "yaw_deg", 0.0) * kDegToRad;
  const Eigen::Vector3d along(std::cos(yaw), std::sin(yaw), 0.0);
  // Each tread is a box from the foot's height up to its own top: a solid flight.
  for (int i = 0; i < steps; ++i) {
    const double h = rise * (i + 1);
    const Eigen::Vector3d c = foot + along * (run * (i + 0.5)) + Eigen::Vector3d(0, 0, 0.5 * h);
    out.push_back(
        std::make_unique<ConvexSolid>(ConvexSolid::box(c, Eigen::Vector3d(run, width, h), yaw)));
  }
}

void readCylinder(const Reader& r, const YAML::Node& n, std::vector<std::unique_ptr<Solid>>& out) {
  const Eigen::Vector2d c = r.vec(n, "centre", 2), z = r.vec(n, "z", 2);
  if (z[1] <= z[0]) r.fail("cylinder.z", "must be [bottom, top] with top > bottom");
  out.push_back(std::make_unique<CylinderSolid>(c[0], c[1], r.positive(n, "radius"), z[0], z[1]));
}

// Seeded rubble: yawed boxes and a few upright cylinders scattered over a rectangle.
void readRubble(const Reader& r, const YAML::Node& n, std::vector<std::unique_ptr<Solid>>& out) {
  const Eigen::Vector2d lo = r.vec(n, "min", 2), hi = r.vec(n, "max", 2);
  const double z = r.number(n, "z", 0.0);
  const int count = r.integer(n, "count", 0, 1, 100000);
  if (count == 0) r.fail("rubble.count", "is missing");
  const Eigen::Vector3d smin = r.vec(n, "size_min", 3), smax = r.vec(n, "size_max", 3);
  if ((smin.array() <= 0).any() || (smax.array() < smin.array()).any()) {
    r.fail("rubble.size_min/size_max", "must be positive with size_max >= size_min");
  }
  std::mt19937 rng(static_cast<uint32_t>(r.integer(n, "seed", 1, 0, 2147483647)));
  auto uni = [&](double a, double b) {
    return a + (b - a) * (static_cast<double>(rng()) / 4294967296.0);
  };
  for (int i = 0; i < count; ++i) {
    const double x = uni(lo[0], hi[0]), y = uni(lo[1], hi[1]);
    const Eigen::Vector3d s(uni(smin[0], smax[0]), uni(smin[1], smax[1]), uni(smin[2], smax[2]));
    if (i % 7 == 6) {
      out.push_back(std::make_unique<CylinderSolid>(x, y, 0.5 * s[0], z, z + s[2]));
    } else {
      // Sunk by a random share of their height: rubble lies half buried, not on its corners.
      const double sink = uni(0.0, 0.4) * s[2];
      out.push_back(std::make_unique<ConvexSolid>(ConvexSolid::box(
          Eigen::Vector3d(x, y, z + 0.5 * s[2] - sink), s, uni(0.0, 3.14159265358979))));
    }
  }
}

// A smooth seeded terrain: a few long waves, rescaled to span exactly `relief` metres.
void readHeightfield(const Reader& r, const YAML::Node& n,
                     std::vector<std::unique_ptr<Solid>>& out) {
  const Eigen::Vector2d lo = r.vec(n, "min", 2), hi = r.vec(n, "max", 2);
  const double spacing = r.positive(n, "spacing");
  const double base = r.number(n, "base_z", 0.0);
  const double relief = r.number(n, "relief", 0.0);
  const double wl_min = r.positive(n, "wavelength_min", 15.0);
  const double wl_max = r.positive(n, "wavelength_max", 40.0);
  const int waves = r.integer(n, "waves", 4, 1, 32);
  const long nx = std::lround((hi[0] - lo[0]) / spacing),
             ny = std::lround((hi[1] - lo[1]) / spacing);
  if (nx < 1 || ny < 1 || 2L * nx * ny > kMaxSolids) {
    r.fail("heightfield.spacing", "gives an empty or too large grid");
  }
  std::mt19937 rng(static_cast<uint32_t>(r.integer(n, "seed", 1, 0, 2147483647)));
  auto uni = [&](double a, double b) {
    return a + (b - a) * (static_cast<double>(rng()) / 4294967296.0);
  };
  struct Wave {
    double kx, ky, phase, amp;
  };
  std::vector<Wave> w;
  for (int i = 0; i < waves; ++i) {
    const double dir = uni(0, 6.283185307179586), wl = uni(wl_min, wl_max);
    const double k = 6.283185307179586 / wl;
    w.push_back({k * std::cos(dir), k * std::sin(dir), uni(0, 6.283185307179586), uni(0.5, 1.0)});
  }
  std::vector<double> h(static_cast<std::size_t>((nx + 1) * (ny + 1)));
  double hmin = 1e300, hmax = -1e300;
  for (long j = 0; j <= ny; ++j) {
    for (long i = 0; i <= nx; ++i) {
      const double x = lo[0] + i * spacing, y = lo[1] + j * spacing;
      double v = 0;
      for (const Wave& q : w) v += q.amp * std::sin(q.kx * x + q.ky * y + q.phase);
      h[j * (nx + 1) + i] = v;
      hmin = std::min(hmin, v);
      hmax = std::max(hmax, v);
    }
  }
  const double scale = hmax > hmin ? relief / (hmax - hmin) : 0.0;
  auto at = [&](long i, long j) {
    return Eigen::Vector3d(lo[0] + i * spacing, lo[1] + j * spacing,
                           base + (h[j * (nx + 1) + i] - hmin) * scale);
  };
  // Each prism reaches only a little below its own triangle: thin boxes keep the BVH tight
  // for grazing rays, and nothing below the ground surface is ever seen or scored.
  auto prism = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const double bottom = std::min({a.z(), b.z(), c.z()}) - 0.3;
    out.push_back(std::make_unique<ConvexSolid>(ConvexSolid::trianglePrism(a, b, c, bottom)));
  };
  for (long j = 0; j < ny; ++j) {
    for (long i = 0; i < nx; ++i) {
      prism(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      prism(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
}

Expectations readExpectations(const Reader& r, const YAML::Node& n) {
  Expectations e;
  if (!n) return e;
  if (!n.IsMap()) r.fail("expect", "must be a map");
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    if (k == "f1_min") {
      e.f1_min = r.number(kv.second, k);
    } else if (k == "coverage_min") {
      e.coverage_min = r.number(kv.second, k);
    } else if (k == "unsafe_rate_max") {
      e.unsafe_rate_max = r.number(kv.second, k);
    } else if (k == "unsafe_cells_max") {
      e.unsafe_cells_max = r.integer(n, k, -1, 0, 1000000000);
    } else if (k == "mixup_max") {
      e.mixup_max = r.number(kv.second, k);
    } else if (k == "level_f1_min") {
      e.level_f1_min = r.number(kv.second, k);
    } else if (k == "unsafe_share_max") {
      e.unsafe_share_max = r.number(kv.second, k);
    } else if (k == "hazard_recall_min") {
      e.hazard_recall_min = r.number(kv.second, k);
    } else if (k.size() > 7 && k.compare(k.size() - 7, 7, "_f1_min") == 0 &&
               surfaceKindFromString(k.substr(0, k.size() - 7))) {
      e.kind_f1_min[static_cast<int>(*surfaceKindFromString(k.substr(0, k.size() - 7)))] =
          r.number(kv.second, k);
    } else {
      r.fail("expect." + k, "is not a known expectation");
    }
  }
  return e;
}

Scene parse(const YAML::Node& root, const std::string& where, const std::string& name) {
  Reader r(where);
  if (!root.IsMap()) r.fail("(top level)", "must be a map");
  Scene s;
  s.name = name;
  s.file = where;
  s.description = r.text(root, "description", "");
  auto kind = sceneKindFromString(r.text(root, "kind", ""));
  if (!kind) r.fail("kind", kind.status().message());
  s.kind = *kind;
  s.resolution_m = r.positive(root, "resolution_m", 0.0);
  s.max_range_m = r.positive(root, "max_range_m", 0.0);
  s.score_radius_m = r.positive(root, "score_radius_m", 5.0);
  s.test_scans = r.integer(root, "test_scans", 0, 0, 1000000);

  if (const YAML::Node sn = root["sensor"]) {
    s.sensor.max_range_m = r.positive(sn, "max_range_m", s.sensor.max_range_m);
    s.sensor.range_noise_m = r.number(sn, "range_noise_m", s.sensor.range_noise_m);
    if (s.sensor.range_noise_m < 0) r.fail("sensor.range_noise_m", "must not be negative");
    s.sensor.skew = r.boolean(sn, "skew", false);
    s.sensor.seed = static_cast<uint32_t>(r.integer(sn, "seed", 1, 0, 2147483647));
    s.sensor_link = r.text(sn, "link", s.sensor_link);
    s.footprint_link = r.text(sn, "footprint_link", s.footprint_link);
    if (const YAML::Node m = sn["mount"]) {
      const Eigen::Vector3d xyz = r.vec(m, "xyz", 3);
      const Eigen::Vector3d rpy =
          m["rpy_deg"] ? Eigen::Vector3d(r.vec(m, "rpy_deg", 3)) : Eigen::Vector3d::Zero();
      s.sensor_mount = Eigen::Translation3d(xyz) *
                       Eigen::AngleAxisd(rpy.z() * kDegToRad, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(rpy.y() * kDegToRad, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(rpy.x() * kDegToRad, Eigen::Vector3d::UnitX());
    }
  }

  if (const YAML::Node tn = root["tactile"]) {
    // `tactile: true`, or a map of the pads' settings.
    if (tn.IsScalar()) {
      s.tactile.enabled = r.boolean(root, "tactile", false);
    } else if (tn.IsMap()) {
      s.tactile.enabled = r.boolean(tn, "enabled", true);
      s.tactile.rate_hz = r.positive(tn, "rate_hz", s.tactile.rate_hz);
      if (const YAML::Node fn = tn["flipper_deg"]) {
        if (fn.IsSequence()) {
          const Eigen::VectorXd a = r.vec(tn, "flipper_deg", 4);
          for (int i = 0; i < 4; ++i) s.tactile.flipper_deg[static_cast<std::size_t>(i)] = a[i];
        } else {
          s.tactile.flipper_deg.fill(r.number(fn, "tactile.flipper_deg"));
        }
      }
    } else {
      r.fail("tactile", "must be true, false or a map");
    }
  }

  const YAML::Node pn = root["path"];
  if (!pn || !pn.IsSequence() || pn.size() < 2) r.fail("path", "needs at least two way points");
  std::vector<Waypoint> wps;
  double speed = 0.5;
  for (const auto& w : pn) {
    Waypoint p;
    p.x = r.number(w["x"], "path.x");
    p.y = r.number(w["y"], "path.y");
    p.z = r.number(w, "z", std::numeric_limits<double>::quiet_NaN());
    speed = r.positive(w, "speed", speed);
    p.speed_mps = speed;
    wps.push_back(p);
  }
  s.path = RobotPath(std::move(wps));
  if (!(s.path.length() > 0)) r.fail("path", "has zero length");

  if (const YAML::Node ln = root["levels"]) {
    if (!ln.IsSequence() || ln.size() == 0) r.fail("levels", "must be a non-empty list");
    for (const auto& l : ln) {
      LevelSpec spec;
      spec.name = r.text(l, "name", "level" + std::to_string(s.levels.size()));
      spec.z_min = r.number(l, "z_min", spec.z_min);
      spec.z_max = r.number(l, "z_max", spec.z_max);
      spec.height = r.number(l, "height", 0.0);
      if (!(spec.z_max > spec.z_min)) r.fail("levels.z_max", "must exceed z_min");
      s.levels.push_back(spec);
    }
  } else {
    LevelSpec spec;
    const double z0 = s.path.waypoints().front().z;
    spec.height = std::isnan(z0) ? 0.0 : z0;
    s.levels.push_back(spec);
  }

  auto exp = Expectations::tightened(Expectations::forKind(s.kind),
                                     readExpectations(r, root["expect"]), where);
  if (!exp) throw SceneError(exp.status().message());
  s.expect = *exp;
  if (s.score_radius_m < s.expect.min_score_radius_m) {
    r.fail("score_radius_m", "must be at least " + std::to_string(s.expect.min_score_radius_m) +
                                 " m for a " + toString(s.kind) + " scene");
  }

  const YAML::Node solids = root["solids"];
  if (!solids || !solids.IsSequence() || solids.size() == 0) {
    r.fail("solids", "must be a non-empty list");
  }
  std::vector<std::unique_ptr<Solid>> out;
  for (const auto& item : solids) {
    if (!item.IsMap() || item.size() != 1) r.fail("solids", "items are one-key maps (box: {...})");
    const std::string type = item.begin()->first.Scalar();
    const YAML::Node n = item.begin()->second;
    const std::size_t first = out.size();
    if (type == "box") {
      readBox(r, n, out);
    } else if (type == "slab") {
      readSlab(r, n, out);
    } else if (type == "table") {
      readTable(r, n, out);
    } else if (type == "ramp") {
      readRamp(r, n, out);
    } else if (type == "stairs") {
      readStairs(r, n, out);
    } else if (type == "cylinder") {
      readCylinder(r, n, out);
    } else if (type == "rubble") {
      readRubble(r, n, out);
    } else if (type == "heightfield") {
      readHeightfield(r, n, out);
    } else {
      r.fail("solids." + type,
             "is not a solid (box, slab, table, ramp, stairs, cylinder, rubble, heightfield)");
    }
    if (static_cast<long>(out.size()) > kMaxSolids) r.fail("solids", "are too many");
    // What the solid's top is: the file's `surface`, else the primitive's usual one.
    SurfaceKind surface = type == "ramp"                              ? SurfaceKind::kRamp
                          : type == "stairs"                          ? SurfaceKind::kStairs
                          : (type == "slab" || type == "heightfield") ? SurfaceKind::kFloor
                                                                      : SurfaceKind::kOther;
    if (n.IsMap() && n["surface"]) {
      auto k = surfaceKindFromString(r.text(n, "surface", ""));
      if (!k) r.fail(type + ".surface", k.status().message());
      surface = *k;
    }
    s.surfaces.resize(out.size(), surface);
    // A table's legs are never ground, whatever its top is tagged.
    if (type == "table") {
      for (std::size_t i = first + 1; i < out.size(); ++i) s.surfaces[i] = SurfaceKind::kOther;
    }
  }
  s.solids = std::make_shared<const SolidBvh>(std::move(out));
  return s;
}

}  // namespace

Result<Scene> parseScene(const std::string& yaml_text, const std::string& name) {
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    std::string short_name = name;
    const auto slash = short_name.find_last_of('/');
    if (slash != std::string::npos) short_name = short_name.substr(slash + 1);
    if (short_name.size() > 5 && short_name.substr(short_name.size() - 5) == ".yaml") {
      short_name.resize(short_name.size() - 5);
    }
    return parse(root, name, short_name);
  } catch (const SceneError& e) {
    return Status::badFile(e.what());
  } catch (const YAML::Exception& e) {
    return Status::badFile(name + ": not valid YAML: " + e.what());
  }
}

Result<Scene> loadScene(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::notFound("loadScene: cannot open scene file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parseScene(text.str(), path);
}

}  // namespace octotrav::scenarios
