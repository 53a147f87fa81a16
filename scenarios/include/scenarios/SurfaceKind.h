#pragma once

#include <array>
#include <string>

#include "octree_trav/Status.h"

namespace octotrav::scenarios {

/// What a top face of the scene is, for scores per kind of surface (docs/scenarios.md,
/// "Scores per kind of surface"). A solid's tag names what its top is; the truth moves floor
/// and deck cells within the footprint radius of a hazard into kNearHazard.
enum class SurfaceKind {
  kFloor,       ///< the ground floor, pit floors, platforms driven on
  kDeck,        ///< an upper deck or slab the robot drives on
  kRamp,        ///< a ramp's slope
  kStairs,      ///< a stair flight's treads
  kNearHazard,  ///< floor or deck within the footprint radius of a hazard cell
  kOther,       ///< the tops of obstacles: walls, tables, beams, kerbs, pillars, rubble
};

constexpr int kSurfaceKinds = 6;
constexpr std::array<SurfaceKind, kSurfaceKinds> kAllSurfaceKinds = {
    SurfaceKind::kFloor,  SurfaceKind::kDeck,       SurfaceKind::kRamp,
    SurfaceKind::kStairs, SurfaceKind::kNearHazard, SurfaceKind::kOther};

const char* toString(SurfaceKind kind);
/// The kinds a scene file may tag a solid with (all but near_hazard, which the truth assigns).
Result<SurfaceKind> surfaceKindFromString(const std::string& s);

}  // namespace octotrav::scenarios
