#pragma once

#include <cmath>

namespace octotrav {

/// The sparse kernel of Melkumyan and Ramos (2009), as Bayesian generalized kernel inference
/// uses it: smooth, 1 at d = 0, exactly 0 from d = length on, so inference stays local.
inline double sparseKernel(double d, double length) {
  if (!(length > 0.0) || d >= length) return 0.0;
  constexpr double kTwoPi = 6.283185307179586;
  const double r = d / length;
  return (2.0 + std::cos(kTwoPi * r)) / 3.0 * (1.0 - r) + std::sin(kTwoPi * r) / kTwoPi;
}

}  // namespace octotrav
