#pragma once

#include <string>
#include <vector>

#include "octree_trav/Status.h"
#include "tactile_layer/PressureMatrix.h"

namespace octotrav::tactile {

enum class InterpolationMethod { kNearest, kLinear, kCubic };

Result<InterpolationMethod> parseInterpolationMethod(const std::string& name);
const char* interpolationMethodName(InterpolationMethod m);

/// A pad's pressure on the refined query grid: node (i, j) lies at (i / subdivisions,
/// j / subdivisions) in contact-point units (contact point (r, c) is node (r * s, c * s)).
struct RefinedGrid {
  int rows = 0;
  int cols = 0;
  int subdivisions = 4;
  std::vector<double> values;  ///< row-major [kPa]

  double at(int i, int j) const { return values[static_cast<std::size_t>(i * cols + j)]; }
  double max() const;
};

/// Refines a pad's pressure matrix (paper Fig. 7): each interval between neighbouring contact
/// points divided into `subdivisions` (4: spacing 0.25 contact-point units).
///  - nearest: the nearest contact point's value (ties at half way go to the higher index);
///  - linear: bilinear between the four surrounding contact points;
///  - cubic: monotone piecewise cubic (MonotoneCurve's Fritsch-Carlson slopes) along each row,
///    then along each column of the result. It reproduces the samples, is exact on planes, and
///    never overshoots: every value lies between the smallest and largest of the four contact
///    points around it (no Runge oscillation, no ringing at a step).
class PressureInterpolator {
 public:
  static RefinedGrid refine(const std::vector<double>& samples, int rows, int cols,
                            InterpolationMethod method, int subdivisions = 4);
  static RefinedGrid refine(const PressureMatrix& m, InterpolationMethod method,
                            int subdivisions = 4) {
    return refine(m.pressure_kpa, m.rows, m.cols, method, subdivisions);
  }
};

}  // namespace octotrav::tactile
