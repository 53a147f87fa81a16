#include "scenarios/Expectations.h"

#include <cmath>
#include <sstream>

namespace octotrav::scenarios {

const char* toString(SceneKind kind) {
  switch (kind) {
    case SceneKind::kTraversable:
      return "traversable";
    case SceneKind::kBlocked:
      return "blocked";
    case SceneKind::kRough:
      return "rough";
    case SceneKind::kMultiLevel:
      return "multi_level";
    case SceneKind::kSite:
      return "site";
    case SceneKind::kGenerated:
      // F1 of traversable on each (kindF1): stairs too, whose treads are mixed.
      return "generated";
  }
  return "?";
}

Result<SceneKind> sceneKindFromString(const std::string& s) {
  for (SceneKind k : {SceneKind::kTraversable, SceneKind::kBlocked, SceneKind::kRough,
                      SceneKind::kMultiLevel, SceneKind::kSite, SceneKind::kGenerated}) {
    if (s == toString(k)) return k;
  }
  return Status::invalid(
      "scene kind '" + s +
      "' is not one of traversable, blocked, rough, multi_level, site, generated");
}

Expectations Expectations::forKind(SceneKind kind) {
  Expectations e;
  e.unsafe_rate_max = 0.005;  // every scene
  // Every scene: a hazard is answered non_traversable, not left unknown or called traversable.
  e.unsafe_share_max = 0.005;
  e.hazard_recall_min = 0.90;
  switch (kind) {
    case SceneKind::kTraversable:
      e.f1_min = 0.95;
      e.coverage_min = 0.90;
      e.min_score_radius_m = 5.0;
      break;
    case SceneKind::kBlocked:
      e.unsafe_cells_max = 0;
      e.f1_min = 0.90;
      break;
    case SceneKind::kRough:
      e.f1_min = 0.85;
      break;
    case SceneKind::kMultiLevel:
      e.mixup_max = 0.005;
      e.level_f1_min = 0.90;
      break;
    case SceneKind::kSite:
      e.f1_min = 0.90;
      break;
    case SceneKind::kGenerated:
      // F1 of traversable on each (kindF1): stairs too, whose treads are mixed.
      e.kind_f1_min[static_cast<int>(SurfaceKind::kFloor)] = 0.95;
      e.kind_f1_min[static_cast<int>(SurfaceKind::kDeck)] = 0.95;
      e.kind_f1_min[static_cast<int>(SurfaceKind::kRamp)] = 0.90;
      e.kind_f1_min[static_cast<int>(SurfaceKind::kStairs)] = 0.90;
      break;
  }
  return e;
}

namespace {
// A minimum: the file may raise it. A maximum: the file may lower it.
Status tightenMin(double fixed, double file, double& out, const std::string& key,
                  const std::string& where) {
  out = fixed;
  if (std::isnan(file)) return Status::ok();
  if (!std::isnan(fixed) && file < fixed) {
    std::ostringstream m;
    m << where << ": expect." << key << " = " << file << " is looser than the fixed " << fixed;
    return Status::invalid(m.str());
  }
  out = file;
  return Status::ok();
}
Status tightenMax(double fixed, double file, double& out, const std::string& key,
                  const std::string& where) {
  out = fixed;
  if (std::isnan(file)) return Status::ok();
  if (!std::isnan(fixed) && file > fixed) {
    std::ostringstream m;
    m << where << ": expect." << key << " = " << file << " is looser than the fixed " << fixed;
    return Status::invalid(m.str());
  }
  out = file;
  return Status::ok();
}
}  // namespace

Result<Expectations> Expectations::tightened(const Expectations& fixed, const Expectations& file,
                                             const std::string& where) {
  Expectations e = fixed;
  Status st;
  if (!(st = tightenMin(fixed.f1_min, file.f1_min, e.f1_min, "f1_min", where))) return st;
  if (!(st = tightenMin(fixed.coverage_min, file.coverage_min, e.coverage_min, "coverage_min",
                        where)))
    return st;
  if (!(st = tightenMax(fixed.unsafe_rate_max, file.unsafe_rate_max, e.unsafe_rate_max,
                        "unsafe_rate_max", where)))
    return st;
  if (!(st = tightenMax(fixed.mixup_max, file.mixup_max, e.mixup_max, "mixup_max", where)))
    return st;
  if (!(st = tightenMin(fixed.level_f1_min, file.level_f1_min, e.level_f1_min, "level_f1_min",
                        where)))
    return st;
  if (!(st = tightenMax(fixed.unsafe_share_max, file.unsafe_share_max, e.unsafe_share_max,
                        "unsafe_share_max", where)))
    return st;
  if (!(st = tightenMin(fixed.hazard_recall_min, file.hazard_recall_min, e.hazard_recall_min,
                        "hazard_recall_min", where)))
    return st;
  for (SurfaceKind k : kAllSurfaceKinds) {
    const int i = static_cast<int>(k);
    if (!(st = tightenMin(fixed.kind_f1_min[i], file.kind_f1_min[i], e.kind_f1_min[i],
                          std::string(toString(k)) + "_f1_min", where)))
      return st;
  }
  if (file.unsafe_cells_max >= 0) {
    if (fixed.unsafe_cells_max >= 0 && file.unsafe_cells_max > fixed.unsafe_cells_max) {
      return Status::invalid(
          where + ": expect.unsafe_cells_max = " + std::to_string(file.unsafe_cells_max) +
          " is looser than the fixed " + std::to_string(fixed.unsafe_cells_max));
    }
    e.unsafe_cells_max = file.unsafe_cells_max;
  }
  return e;
}

std::string Expectations::print() const {
  std::ostringstream s;
  auto put = [&](const char* k, double v) {
    if (!std::isnan(v)) s << k << ": " << v << "\n";
  };
  put("f1_min", f1_min);
  put("coverage_min", coverage_min);
  put("unsafe_rate_max", unsafe_rate_max);
  if (unsafe_cells_max >= 0) s << "unsafe_cells_max: " << unsafe_cells_max << "\n";
  put("mixup_max", mixup_max);
  put("level_f1_min", level_f1_min);
  put("unsafe_share_max", unsafe_share_max);
  put("hazard_recall_min", hazard_recall_min);
  for (SurfaceKind k : kAllSurfaceKinds) {
    put((std::string(toString(k)) + "_f1_min").c_str(), kind_f1_min[static_cast<int>(k)]);
  }
  return s.str();
}

}  // namespace octotrav::scenarios
