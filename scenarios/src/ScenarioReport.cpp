#include "scenarios/ScenarioReport.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "octree_trav/image/GridPicture.h"
#include "octree_trav/image/PngWriter.h"
#include "octree_trav/util/AtomicFile.h"
#include "octree_trav/util/JsonText.h"

namespace octotrav::scenarios {

namespace {

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", digits, v);
  return b;
}

std::string pad(const std::string& s, std::size_t w, bool left = false) {
  if (s.size() >= w) return s;
  return left ? s + std::string(w - s.size(), ' ') : std::string(w - s.size(), ' ') + s;
}

std::string jsonScores(const ScoreSet& s) {
  std::ostringstream o;
  o << "{\"name\": " << util::jsonString(s.name) << ", \"cells\": " << s.cells
    << ", \"border_excluded\": " << s.border << ", \"observed\": " << s.observed
    << ", \"truth_traversable\": " << s.truth_traversable << ", \"true_pos\": " << s.true_pos
    << ", \"unsafe_cells\": " << s.false_pos << ", \"unsafe_observed\": " << s.observed_false_pos
    << ", \"false_neg\": " << s.false_neg << ", \"map_non_traversable\": " << s.map_non_traversable
    << ", \"map_unknown\": " << s.map_unknown << ", \"hazards\": " << s.hazards
    << ", \"hazards_observed\": " << s.hazards_observed
    << ", \"hazards_found\": " << s.hazards_found << ", \"hazards_unknown\": " << s.hazards_unknown
    << ", \"precision\": " << fixed(s.precision(), 6) << ", \"recall\": " << fixed(s.recall(), 6)
    << ", \"f1\": " << fixed(s.f1(), 6) << ", \"hazard_f1\": " << fixed(s.hazardF1(), 6)
    << ", \"hazard_recall\": " << fixed(s.hazardRecall(), 6)
    << ", \"unsafe_rate\": " << fixed(s.unsafeRate(), 6)
    << ", \"unsafe_share_of_hazards\": " << fixed(s.unsafeShareOfHazards(), 6)
    << ", \"coverage\": " << fixed(s.coverage(), 6)
    << ", \"unknown_share\": " << fixed(s.unknownShare(), 6)
    << ", \"overlap_answers\": " << s.overlap_answers << ", \"mixups\": " << s.mixups
    << ", \"mixup_rate\": " << fixed(s.mixupRate(), 6) << "}";
  return o.str();
}

Status writeText(const std::string& path, const std::string& text) {
  return util::writeFileAtomically(path, "JSON", [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    return out ? Status::ok() : Status::io("cannot write '" + tmp + "'");
  });
}

// The grid of truth cells of one level over the scored area.
struct LevelGrid {
  Grid2D truth;
  std::vector<int8_t> verdict;  // CellVerdict + 1 per cell, 0 where no cell
};

LevelGrid levelGrid(const ScenarioResult& r, int level, double height) {
  const GroundTruth& g = *r.truth;
  int ix_lo = 1 << 30, iy_lo = 1 << 30, ix_hi = -(1 << 30), iy_hi = -(1 << 30);
  for (const TruthCell& c : g.cells()) {
    if (c.level != level) continue;
    ix_lo = std::min(ix_lo, c.ix);
    iy_lo = std::min(iy_lo, c.iy);
    ix_hi = std::max(ix_hi, c.ix);
    iy_hi = std::max(iy_hi, c.iy);
  }
  LevelGrid lg;
  Grid2D& t = lg.truth;
  if (ix_hi < ix_lo) return lg;
  t.resolution = g.resolution();
  t.origin_x = ix_lo * g.resolution();
  t.origin_y = iy_lo * g.resolution();
  t.height = height;
  t.width = static_cast<uint32_t>(ix_hi - ix_lo + 1);
  t.rows = static_cast<uint32_t>(iy_hi - iy_lo + 1);
  const std::size_t n = static_cast<std::size_t>(t.width) * t.rows;
  t.data.assign(n, -1);
  t.state.assign(n, static_cast<int8_t>(TravState::kUnknown));
  t.t.assign(n, std::nanf(""));
  lg.verdict.assign(n, 0);
  std::vector<double> z_drawn(n, 0.0);
  for (const TruthCell& c : g.cells()) {
    if (c.level != level) continue;
    const std::size_t k = static_cast<std::size_t>(c.iy - iy_lo) * t.width + (c.ix - ix_lo);
    // Where a level holds several tops of one column, the one nearest the height is drawn.
    if (lg.verdict[k] != 0 && std::abs(c.z - height) >= std::abs(z_drawn[k] - height)) continue;
    z_drawn[k] = c.z;
    t.state[k] = static_cast<int8_t>(c.state);
    t.t[k] = c.t;
    t.data[k] = static_cast<int8_t>(std::lround(100.0 * c.t));
    lg.verdict[k] = static_cast<int8_t>(static_cast<int>(judgeCell(*r.map, g, c, nullptr)) + 1);
  }
  return lg;
}

Status writeErrorsPng(const LevelGrid& lg, const std::string& path) {
  const Grid2D& t = lg.truth;
  const uint32_t px = std::max<uint32_t>(1, std::min<uint32_t>(8, 800 / std::max(t.width, t.rows)));
  image::RgbaImage img(t.width * px, t.rows * px, image::Rgba{255, 255, 255, 255});
  // Correct traversable: pale green; correct hazard: pale red; unsafe: magenta; missed
  // traversable: orange; hazard left unknown: grey; border band: light blue; not observed by
  // any ray: pale yellow.
  const image::Rgba colours[8] = {{255, 255, 255, 255}, {190, 230, 190, 255}, {235, 190, 190, 255},
                                  {230, 0, 230, 255},   {255, 150, 0, 255},   {170, 170, 170, 255},
                                  {170, 210, 255, 255}, {250, 245, 200, 255}};
  for (uint32_t j = 0; j < t.rows; ++j) {
    for (uint32_t i = 0; i < t.width; ++i) {
      const int v = lg.verdict[static_cast<std::size_t>(j) * t.width + i];
      img.fillRect(static_cast<int>(i * px), static_cast<int>((t.rows - 1 - j) * px),
                   static_cast<int>(px), static_cast<int>(px), colours[std::clamp(v, 0, 7)]);
    }
  }
  return image::writePng(img, path);
}

std::string safeName(const std::string& s) {
  std::string o = s;
  for (char& c : o) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  }
  return o;
}

}  // namespace

std::string formatScoreTable(const std::vector<const ScenarioResult*>& results) {
  std::ostringstream o;
  o << pad("scenario", 22, true) << pad("kind", 12, true) << pad("res", 5) << pad("scans", 6)
    << pad("cells", 8) << pad("border", 7) << pad("F1", 7) << pad("prec", 7) << pad("recall", 7)
    << pad("unsafe", 7) << pad("unsafe%", 8) << pad("cover", 7) << pad("mixup%", 7)
    << pad("hazards", 8) << pad("haz_rec", 8) << pad("uns/haz%", 9) << "  result\n";
  for (const ScenarioResult* r : results) {
    for (std::size_t i = 0; i < r->scores.size(); ++i) {
      // Levels get their own rows only where there are several.
      if (i > 0 && r->scores.size() <= 2) break;
      const ScoreSet& s = r->scores[i];
      const std::string label = i == 0 ? r->name : "  " + r->name + "/" + s.name;
      o << pad(label, 22, true) << pad(i == 0 ? toString(r->kind) : "", 12, true)
        << pad(i == 0 ? fixed(r->resolution_m, 2) : "", 5)
        << pad(i == 0 ? std::to_string(r->scans) : "", 6) << pad(std::to_string(s.cells), 8)
        << pad(std::to_string(s.border), 7) << pad(fixed(s.f1(), 3), 7)
        << pad(fixed(s.precision(), 3), 7) << pad(fixed(s.recall(), 3), 7)
        << pad(std::to_string(s.false_pos), 7) << pad(fixed(100 * s.unsafeRate(), 2), 8)
        << pad(fixed(100 * s.coverage(), 1), 7)
        << pad(s.overlap_answers ? fixed(100 * s.mixupRate(), 2) : "-", 7)
        << pad(std::to_string(s.hazards), 8)
        << pad(s.hazards_observed ? fixed(s.hazardRecall(), 3) : "-", 8)
        << pad(s.hazards ? fixed(100 * s.unsafeShareOfHazards(), 2) : "-", 9);
      if (i == 0) o << "  " << (r->passed() ? "pass" : "FAIL");
      o << "\n";
    }
  }
  // Per kind of surface: the observed cells, the F1 the kind is judged by (of non_traversable
  // on stairs), the hazards and how they were answered, the unknown share.
  o << pad("per kind of surface", 34, true) << pad("cells", 8) << pad("observed", 9) << pad("F1", 7)
    << pad("hazards", 8) << pad("observed", 9) << pad("haz_rec", 8) << pad("unknown", 8)
    << pad("unsafe", 7) << pad("uns/haz%", 9) << pad("unknown%", 9) << "\n";
  for (const ScenarioResult* r : results) {
    for (SurfaceKind k : kAllSurfaceKinds) {
      const ScoreSet& s = r->kinds[static_cast<int>(k)];
      if (s.cells == 0) continue;
      o << pad(r->name + "/" + toString(k), 34, true) << pad(std::to_string(s.cells), 8)
        << pad(std::to_string(s.observed), 9) << pad(s.observed ? fixed(kindF1(s, k), 3) : "-", 7)
        << pad(std::to_string(s.hazards), 8) << pad(std::to_string(s.hazards_observed), 9)
        << pad(s.hazards_observed ? fixed(s.hazardRecall(), 3) : "-", 8)
        << pad(std::to_string(s.hazards_unknown), 8) << pad(std::to_string(s.false_pos), 7)
        << pad(s.hazards ? fixed(100 * s.unsafeShareOfHazards(), 2) : "-", 9)
        << pad(s.observed ? fixed(100 * s.unknownShare(), 2) : "-", 9) << "\n";
    }
  }
  // The simulated pads, for the scenes that have them: frames sent, contacts above the
  // fuser's threshold, touched voxels, their share on the true ground, blind-spot fill.
  bool any_tactile = false;
  for (const ScenarioResult* r : results) any_tactile = any_tactile || r->tactile.enabled;
  if (any_tactile) {
    o << pad("tactile", 22, true) << pad("frames", 7) << pad("contacts", 9) << pad("touched", 8)
      << pad("on_ground%", 11) << pad("column%", 8) << pad("filled", 7) << "\n";
    for (const ScenarioResult* r : results) {
      const TactileScores& t = r->tactile;
      if (!t.enabled) continue;
      o << pad(r->name, 22, true) << pad(std::to_string(t.frames), 7)
        << pad(std::to_string(t.contacts), 9) << pad(std::to_string(t.touched_voxels), 8)
        << pad(t.touched_voxels ? fixed(100 * t.onGroundShare(), 2) : "-", 11)
        << pad(t.touched_voxels ? fixed(100.0 * t.on_ground_column / t.touched_voxels, 2) : "-", 8)
        << pad(std::to_string(t.filled), 7) << "\n";
    }
  }
  for (const ScenarioResult* r : results) {
    for (const std::string& f : r->failures) o << r->name << ": " << f << "\n";
  }
  return o.str();
}

std::string scoresJson(const Scene& scene, const ScenarioResult& r) {
  std::ostringstream o;
  o << "{\n  \"scenario\": " << util::jsonString(r.name)
    << ",\n  \"kind\": " << util::jsonString(toString(r.kind))
    << ",\n  \"resolution_m\": " << r.resolution_m << ",\n  \"scans\": " << r.scans
    << ",\n  \"rays\": " << r.rays << ",\n  \"returns\": " << r.returns
    << ",\n  \"seconds\": {\"sensor\": " << fixed(r.seconds_sensor, 3)
    << ", \"insert\": " << fixed(r.seconds_insert, 3)
    << ", \"truth\": " << fixed(r.seconds_truth, 3) << ", \"score\": " << fixed(r.seconds_score, 3)
    << "},\n  \"score_radius_m\": " << scene.score_radius_m;
  if (r.tactile.enabled) {
    const TactileScores& t = r.tactile;
    o << ",\n  \"tactile\": {\"frames\": " << t.frames << ", \"contacts\": " << t.contacts
      << ", \"touched_voxels\": " << t.touched_voxels << ", \"on_ground\": " << t.on_ground
      << ", \"on_ground_own_column\": " << t.on_ground_column << ", \"on_ground_share\": "
      << (t.touched_voxels ? fixed(t.onGroundShare(), 6) : std::string("null"))
      << ", \"filled\": " << t.filled << ", \"seconds\": " << fixed(t.seconds, 3) << "}";
  }
  o << ",\n  \"scores\": [";
  for (std::size_t i = 0; i < r.scores.size(); ++i) {
    o << (i ? ",\n    " : "\n    ") << jsonScores(r.scores[i]);
  }
  o << "\n  ],\n  \"kinds\": [";
  for (SurfaceKind k : kAllSurfaceKinds) {
    const ScoreSet& s = r.kinds[static_cast<int>(k)];
    std::string js = jsonScores(s);
    js.insert(js.size() - 1, ", \"kind_f1\": " + fixed(kindF1(s, k), 6));
    o << (k == SurfaceKind::kFloor ? "\n    " : ",\n    ") << js;
  }
  o << "\n  ],\n  \"passed\": " << (r.passed() ? "true" : "false") << ",\n  \"failures\": [";
  for (std::size_t i = 0; i < r.failures.size(); ++i) {
    o << (i ? ", " : "") << util::jsonString(r.failures[i]);
  }
  o << "]\n}\n";
  return o.str();
}

Status writeReport(const std::string& dir, const Scene& scene, const ScenarioResult& r) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::io("writeReport: cannot create '" + dir + "': " + ec.message());
  const std::string base = dir + "/" + safeName(r.name);
  if (Status st = r.map->save(base + ".ot"); !st) return st;
  for (std::size_t l = 0; l < scene.levels.size(); ++l) {
    const LevelSpec& level = scene.levels[l];
    const LevelGrid lg = levelGrid(r, static_cast<int>(l), level.height);
    if (lg.truth.width == 0) continue;
    const std::string stem = base + "_" + safeName(level.name);
    const Grid2D& t = lg.truth;
    const Grid2D map =
        r.map->project(level.height, t.origin_x, t.origin_y, t.origin_x + t.width * t.resolution,
                       t.origin_y + t.rows * t.resolution);
    image::GridPictureOptions opt;
    opt.t_threshold = r.map->params().t_threshold;
    opt.title = r.name + " / " + level.name +
                ": map, 2D projection at z = " + fixed(level.height, 2) + " m";
    if (map.width > 0 && map.rows > 0) {
      if (Status st = image::writeGridPng(map, stem + "_map.png", opt); !st) return st;
    }
    opt.title = r.name + " / " + level.name + ": ground truth";
    if (Status st = image::writeGridPng(t, stem + "_truth.png", opt); !st) return st;
    if (Status st = writeErrorsPng(lg, stem + "_errors.png"); !st) return st;
  }
  return writeText(base + "_scores.json", scoresJson(scene, r));
}

}  // namespace octotrav::scenarios
