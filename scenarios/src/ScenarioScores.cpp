#include "scenarios/ScenarioScores.h"

#include <cmath>

namespace octotrav::scenarios {

namespace {
double ratio(std::size_t a, std::size_t b) {
  return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b);
}
}  // namespace

double ScoreSet::precision() const {
  // No traversable answer at all: nothing was claimed, so nothing was claimed wrongly.
  return true_pos + false_pos == 0 ? 1.0 : ratio(true_pos, true_pos + false_pos);
}
double ScoreSet::recall() const {
  return truth_traversable == 0 ? 1.0 : ratio(true_pos, truth_traversable);
}
double ScoreSet::f1() const {
  const double p = precision(), r = recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}
double ScoreSet::unsafeRate() const { return ratio(false_pos, cells); }
double ScoreSet::unsafeShareOfHazards() const {
  return ratio(false_pos, cells - truth_traversable);
}
double ScoreSet::coverage() const { return cells == 0 ? 0.0 : 1.0 - ratio(map_unknown, cells); }
double ScoreSet::mixupRate() const { return ratio(mixups, overlap_answers); }

CellVerdict judgeCell(const TraversabilityMap& map, const GroundTruth& truth, const TruthCell& c,
                      bool* mixup) {
  const VoxelAnswer a = map.query(c.x, c.y, c.z);
  if (mixup) {
    *mixup = false;
    if (a.found && c.tops_in_column > 1) {
      // Answered from another ground surface of the column than the one asked about.
      const double mine = std::abs(a.z - c.z);
      for (float top : truth.tops(c.ix, c.iy)) {
        if (std::abs(top - c.z) > 1e-6 && std::abs(a.z - top) < mine) *mixup = true;
      }
    }
  }
  if (c.border) return CellVerdict::kBorder;
  const bool truth_ok = c.state == TravState::kTraversable;
  switch (a.state) {
    case TravState::kTraversable:
      return truth_ok ? CellVerdict::kTruePositive : CellVerdict::kUnsafe;
    case TravState::kNonTraversable:
      return truth_ok ? CellVerdict::kMissed : CellVerdict::kTrueNegative;
    default:
      return truth_ok ? CellVerdict::kMissed : CellVerdict::kUnknownHazard;
  }
}

std::vector<ScoreSet> scoreMap(const TraversabilityMap& map, const GroundTruth& truth,
                               const Scene& scene) {
  std::vector<ScoreSet> sets(1 + scene.levels.size());
  sets[0].name = "all";
  for (std::size_t l = 0; l < scene.levels.size(); ++l) sets[l + 1].name = scene.levels[l].name;
  for (const TruthCell& c : truth.cells()) {
    if (c.level < 0) continue;
    ScoreSet* targets[2] = {&sets[0], &sets[c.level + 1]};
    if (c.border) {
      for (ScoreSet* s : targets) ++s->border;
      continue;
    }
    bool mixup = false;
    const VoxelAnswer a = map.query(c.x, c.y, c.z);
    judgeCell(map, truth, c, &mixup);
    for (ScoreSet* s : targets) {
      ++s->cells;
      const bool truth_ok = c.state == TravState::kTraversable;
      if (truth_ok) ++s->truth_traversable;
      if (a.state == TravState::kTraversable) {
        ++(truth_ok ? s->true_pos : s->false_pos);
      } else {
        if (truth_ok) ++s->false_neg;
        ++(a.state == TravState::kNonTraversable ? s->map_non_traversable : s->map_unknown);
      }
      if (a.found && c.tops_in_column > 1) {
        ++s->overlap_answers;
        if (mixup) ++s->mixups;
      }
    }
  }
  return sets;
}

}  // namespace octotrav::scenarios
