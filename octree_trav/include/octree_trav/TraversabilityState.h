#pragma once

#include <cstdint>
#include <string>

namespace octotrav {

/// Traversability state of a place on the ground (docs/design.md section 2). The numbers are the
/// wire's and the Python module's.
enum class TravState : int8_t {
  kTraversable = 0,
  kNonTraversable = 1,
  kUnknown = 2,
};

/// Cell state of equation (2).
enum class CellState : int8_t {
  kFree = 0,
  kOccupied = 1,
  kUnknown = 2,
};

inline const char* toString(TravState s) {
  switch (s) {
    case TravState::kTraversable:
      return "traversable";
    case TravState::kNonTraversable:
      return "non_traversable";
    default:
      return "unknown";
  }
}

inline const char* toString(CellState s) {
  switch (s) {
    case CellState::kFree:
      return "free";
    case CellState::kOccupied:
      return "occupied";
    default:
      return "unknown";
  }
}

}  // namespace octotrav
