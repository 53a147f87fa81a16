#include "scenarios/SurfaceKind.h"

namespace octotrav::scenarios {

const char* toString(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::kFloor:
      return "floor";
    case SurfaceKind::kDeck:
      return "deck";
    case SurfaceKind::kRamp:
      return "ramp";
    case SurfaceKind::kStairs:
      return "stairs";
    case SurfaceKind::kNearHazard:
      return "near_hazard";
    case SurfaceKind::kOther:
      return "other";
  }
  return "?";
}

Result<SurfaceKind> surfaceKindFromString(const std::string& s) {
  for (SurfaceKind k : kAllSurfaceKinds) {
    if (k != SurfaceKind::kNearHazard && s == toString(k)) return k;
  }
  return Status::invalid("surface '" + s + "' is not one of floor, deck, ramp, stairs, other");
}

}  // namespace octotrav::scenarios
