#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "octree_trav/TraversabilityMap.h"
#include "scenarios/GroundTruth.h"

namespace octotrav::scenarios {

/// The map against the truth over a set of scored cells (docs/scenarios.md, "Scores").
struct ScoreSet {
  std::string name;        ///< "all" or a level's name
  std::size_t cells = 0;   ///< scored cells (border band excluded)
  std::size_t border = 0;  ///< cells left out as within one cell of a truth border
  std::size_t truth_traversable = 0;
  std::size_t true_pos = 0;   ///< truth traversable, map traversable
  std::size_t false_pos = 0;  ///< truth non_traversable, map traversable: unsafe
  std::size_t false_neg = 0;  ///< truth traversable, map non_traversable or unknown
  std::size_t map_non_traversable = 0;
  std::size_t map_unknown = 0;      ///< no surface voxel, or too uncertain
  std::size_t overlap_answers = 0;  ///< answered cells of columns with several ground levels
  std::size_t mixups = 0;           ///< of those, answered from another level's surface

  double precision() const;
  double recall() const;
  double f1() const;
  /// Unsafe cells over scored cells.
  double unsafeRate() const;
  /// Unsafe cells over truth non_traversable cells (how often the map misses a hazard).
  double unsafeShareOfHazards() const;
  double coverage() const;
  double mixupRate() const;
};

/// Queries the map at each truth cell's ground height and counts.
/// @param scored cells eligible for scoring (in scope and in a level)
/// @return the set over all levels first, then one set per level of the scene
std::vector<ScoreSet> scoreMap(const TraversabilityMap& map, const GroundTruth& truth,
                               const Scene& scene);

/// The map's answer for one truth cell, as scoreMap judges it (also drawn in the report).
enum class CellVerdict { kTruePositive, kTrueNegative, kUnsafe, kMissed, kUnknownHazard, kBorder };
CellVerdict judgeCell(const TraversabilityMap& map, const GroundTruth& truth, const TruthCell& c,
                      bool* mixup);

}  // namespace octotrav::scenarios
