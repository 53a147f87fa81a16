#include "scenarios/ScenarioScores.h"

#include <cmath>

namespace octotrav::scenarios {

namespace {
double ratio(std::size_t a, std::size_t b) {
  return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b);
}
double harmonic(double p, double r) { return p + r > 0 ? 2 * p * r / (p + r) : 0.0; }
// Answered from another ground surface of the column than the one asked about.
bool isMixup(const VoxelAnswer& a, const GroundTruth& truth, const TruthCell& c) {
  if (!a.found || c.tops_in_column < 2) return false;
  const double mine = std::abs(a.z - c.z);
  for (float top : truth.tops(c.ix, c.iy)) {
    if (std::abs(top - c.z) > 1e-6 && std::abs(a.z - top) < mine) return true;
  }
  return false;
}
}  // namespace

double ScoreSet::precision() const {
  // No traversable answer at all: nothing was claimed, so nothing was claimed wrongly.
  return true_pos + observed_false_pos == 0 ? 1.0 : ratio(true_pos, true_pos + observed_false_pos);
}
double ScoreSet::recall() const {
  return truth_traversable == 0 ? 1.0 : ratio(true_pos, truth_traversable);
}
double ScoreSet::f1() const {
  // No traversable cell to find and none answered traversable (a kind all hazard, such as a
  // flight with risers of h*): nothing was missed, nothing claimed wrongly. Spelled out, not
  // left to the conventions of precision and recall.
  if (truth_traversable == 0 && true_pos + observed_false_pos == 0) return 1.0;
  return harmonic(precision(), recall());
}
double ScoreSet::hazardRecall() const {
  return hazards_observed == 0 ? 1.0 : ratio(hazards_found, hazards_observed);
}
double ScoreSet::hazardF1() const {
  const double p = map_non_traversable == 0 ? 1.0 : ratio(hazards_found, map_non_traversable);
  return harmonic(p, hazardRecall());
}
double ScoreSet::unsafeRate() const { return ratio(false_pos, cells); }
double ScoreSet::unsafeShareOfHazards() const { return ratio(false_pos, hazards); }
double ScoreSet::coverage() const { return observed == 0 ? 0.0 : 1.0 - unknownShare(); }
double ScoreSet::unknownShare() const { return ratio(map_unknown, observed); }
double ScoreSet::mixupRate() const { return ratio(mixups, overlap_answers); }

double kindF1(const ScoreSet& s, SurfaceKind kind) {
  return kind == SurfaceKind::kOther ? s.hazardF1() : s.f1();
}

CellVerdict judgeCell(const TraversabilityMap& map, const GroundTruth& truth, const TruthCell& c,
                      bool* mixup) {
  const VoxelAnswer a = map.query(c.x, c.y, c.z);
  if (mixup) *mixup = isMixup(a, truth, c);
  if (c.border) return CellVerdict::kBorder;
  const bool truth_ok = c.state == TravState::kTraversable;
  if (a.state == TravState::kTraversable && !truth_ok) return CellVerdict::kUnsafe;
  if (!c.observed()) return CellVerdict::kUnobserved;
  switch (a.state) {
    case TravState::kTraversable:
      return CellVerdict::kTruePositive;
    case TravState::kNonTraversable:
      return truth_ok ? CellVerdict::kMissed : CellVerdict::kTrueNegative;
    default:
      return truth_ok ? CellVerdict::kMissed : CellVerdict::kUnknownHazard;
  }
}

ScoreSets scoreMap(const TraversabilityMap& map, const GroundTruth& truth, const Scene& scene,
                   const std::function<bool(double, double)>& scored) {
  ScoreSets out;
  out.levels.resize(1 + scene.levels.size());
  out.levels[0].name = "all";
  for (std::size_t l = 0; l < scene.levels.size(); ++l)
    out.levels[l + 1].name = scene.levels[l].name;
  for (SurfaceKind k : kAllSurfaceKinds) out.kinds[static_cast<int>(k)].name = toString(k);
  for (const TruthCell& c : truth.cells()) {
    if (c.level < 0) continue;
    if (scored && !scored(c.x, c.y)) continue;
    ScoreSet* targets[3] = {&out.levels[0], &out.levels[c.level + 1],
                            &out.kinds[static_cast<int>(c.kind)]};
    if (c.border) {
      for (ScoreSet* s : targets) ++s->border;
      continue;
    }
    const VoxelAnswer a = map.query(c.x, c.y, c.z);
    const bool mixup = isMixup(a, truth, c);
    const bool truth_ok = c.state == TravState::kTraversable;
    const bool seen = c.observed();
    for (ScoreSet* s : targets) {
      ++s->cells;
      if (!truth_ok) ++s->hazards;
      if (!truth_ok && a.state == TravState::kTraversable) ++s->false_pos;
      if (!seen) continue;
      ++s->observed;
      if (truth_ok) ++s->truth_traversable;
      if (!truth_ok) ++s->hazards_observed;
      if (a.state == TravState::kTraversable) {
        ++(truth_ok ? s->true_pos : s->observed_false_pos);
      } else {
        if (truth_ok) ++s->false_neg;
        if (a.state == TravState::kNonTraversable) {
          ++s->map_non_traversable;
          if (!truth_ok) ++s->hazards_found;
        } else {
          ++s->map_unknown;
          if (!truth_ok) ++s->hazards_unknown;
        }
      }
      if (a.found && c.tops_in_column > 1) {
        ++s->overlap_answers;
        if (mixup) ++s->mixups;
      }
    }
  }
  return out;
}

}  // namespace octotrav::scenarios
