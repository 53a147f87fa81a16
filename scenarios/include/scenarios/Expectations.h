#pragma once

#include <array>
#include <limits>
#include <string>

#include "octree_trav/Status.h"
#include "scenarios/SurfaceKind.h"

namespace octotrav::scenarios {

/// The kinds of scene; each has fixed expectations that a scene file may tighten only.
enum class SceneKind {
  kTraversable,  ///< flat floor, ramps and steps below the limits, the corridor
  kBlocked,      ///< ramps and steps above the limits, the ledge, the overhangs
  kRough,        ///< stair flight, rubble
  kMultiLevel,   ///< two-storey building
  kSite,         ///< the large site
  kGenerated,    ///< a world of `octotrav scenario generate`: the targets per kind of surface
};

const char* toString(SceneKind kind);
Result<SceneKind> sceneKindFromString(const std::string& s);

/// Pass marks of a scenario. NaN (or -1 for counts) means "not checked".
struct Expectations {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double f1_min = kUnset;             ///< F1 of traversable over all scored cells
  double coverage_min = kUnset;       ///< share of scored cells answered known
  double unsafe_rate_max = kUnset;    ///< unsafe cells / scored cells
  long unsafe_cells_max = -1;         ///< unsafe cells, absolute
  double mixup_max = kUnset;          ///< wrong-level answers / answers where levels overlap
  double level_f1_min = kUnset;       ///< F1 of traversable on each level alone
  double min_score_radius_m = 0.0;    ///< the scored band around the path is at least this wide
  double unsafe_share_max = kUnset;   ///< unsafe cells / truth hazard cells
  double hazard_recall_min = kUnset;  ///< observed hazards answered non_traversable, of all
  /// F1 per kind of surface (ScoreSet::kindF1), by SurfaceKind; NaN: not checked.
  std::array<double, kSurfaceKinds> kind_f1_min = {kUnset, kUnset, kUnset, kUnset, kUnset, kUnset};

  /// The fixed expectations of a kind of scene.
  static Expectations forKind(SceneKind kind);
  /// Takes the file's values over `fixed`, refusing any that is looser (message names the key).
  static Result<Expectations> tightened(const Expectations& fixed, const Expectations& file,
                                        const std::string& where);
  std::string print() const;
};

}  // namespace octotrav::scenarios
