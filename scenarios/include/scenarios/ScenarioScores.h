#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "octree_trav/TraversabilityMap.h"
#include "scenarios/GroundTruth.h"
#include "scenarios/SurfaceKind.h"

namespace octotrav::scenarios {

/// The map against the truth over a set of scored cells (docs/scenarios.md, "Scores"). Unsafe
/// answers count on every scored cell; the rest on the observed ones only (a cell no ray saw
/// cannot be asked of the map).
struct ScoreSet {
  std::string name;           ///< "all", a level's name or a kind of surface
  std::size_t cells = 0;      ///< scored cells (border band excluded), observed or not
  std::size_t border = 0;     ///< cells left out as within one cell of a truth border
  std::size_t observed = 0;   ///< of the scored cells, those the sensor observed
  std::size_t hazards = 0;    ///< truth non_traversable among the scored cells
  std::size_t false_pos = 0;  ///< truth non_traversable, map traversable: unsafe (any cell)
  // Over the observed cells:
  std::size_t truth_traversable = 0;
  std::size_t true_pos = 0;             ///< truth traversable, map traversable
  std::size_t false_neg = 0;            ///< truth traversable, map non_traversable or unknown
  std::size_t observed_false_pos = 0;   ///< the unsafe cells among them
  std::size_t map_non_traversable = 0;  ///< answers non_traversable
  std::size_t map_unknown = 0;          ///< no surface voxel, or too uncertain
  std::size_t hazards_observed = 0;
  std::size_t hazards_found = 0;    ///< observed hazards answered non_traversable
  std::size_t hazards_unknown = 0;  ///< observed hazards answered unknown
  std::size_t overlap_answers = 0;  ///< answered cells of columns with several ground levels
  std::size_t mixups = 0;           ///< of those, answered from another level's surface

  double precision() const;
  double recall() const;
  /// F1 of `traversable` over the observed cells; 1 when no observed cell is traversable by
  /// the truth and none is answered traversable (nothing to find, nothing claimed wrongly).
  double f1() const;
  /// F1 of `non_traversable` over the observed cells (hazards found against hazards claimed).
  double hazardF1() const;
  /// Observed hazards answered non_traversable (not unknown, not traversable), of all observed
  /// hazards; 1 when there is none.
  double hazardRecall() const;
  /// Unsafe cells over scored cells.
  double unsafeRate() const;
  /// Unsafe cells over truth non_traversable cells (how often the map misses a hazard).
  double unsafeShareOfHazards() const;
  /// Share of the observed cells the map answers traversable or non_traversable.
  double coverage() const;
  /// Share of the observed cells the map answers unknown.
  double unknownShare() const;
  double mixupRate() const;
};

/// The F1 a kind of surface is judged by: of `non_traversable` on the tops of obstacles (nearly
/// every one is a hazard, so F1 of traversable says nothing there), of `traversable` on every
/// other kind, stairs too: a tread whose footprint meets only its own risers (under h*) is
/// traversable, so a flight is mixed, as a ramp with drops at its sides is.
double kindF1(const ScoreSet& s, SurfaceKind kind);

/// Every score of a run: over all scored cells, per level, per kind of surface.
struct ScoreSets {
  std::vector<ScoreSet> levels;               ///< "all" first, then one set per level of the scene
  std::array<ScoreSet, kSurfaceKinds> kinds;  ///< by SurfaceKind
};

/// Queries the map at each truth cell's ground height and counts. Cells in a level, out of the
/// border band and with scored(x, y) (default: all) are scored.
ScoreSets scoreMap(const TraversabilityMap& map, const GroundTruth& truth, const Scene& scene,
                   const std::function<bool(double, double)>& scored = {});

/// The map's answer for one truth cell, as scoreMap judges it (also drawn in the report).
enum class CellVerdict {
  kTruePositive,
  kTrueNegative,
  kUnsafe,
  kMissed,
  kUnknownHazard,
  kBorder,
  kUnobserved,
};
CellVerdict judgeCell(const TraversabilityMap& map, const GroundTruth& truth, const TruthCell& c,
                      bool* mixup);

}  // namespace octotrav::scenarios
