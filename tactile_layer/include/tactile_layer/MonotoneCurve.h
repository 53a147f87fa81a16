#pragma once

#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::tactile {

/// A monotone piecewise-cubic Hermite interpolant (Fritsch-Carlson, with Fritsch-Butland
/// weighted harmonic-mean slopes): it passes through every knot, never overshoots between two
/// knots (on each interval it stays between the two knot values), is monotone wherever the data
/// are, and is exact on straight lines. Outside the knots it holds the end values.
class MonotoneCurve {
 public:
  MonotoneCurve() = default;

  /// @param x knots, strictly increasing, finite; @param y values at the knots, finite.
  /// Refuses fewer than two knots, unequal lengths, non-increasing or non-finite knots.
  static Result<MonotoneCurve> fit(const std::vector<double>& x, const std::vector<double>& y);

  double operator()(double x) const;
  /// The smallest x in [front(), back()] with f(x) >= y, for non-decreasing data (bisection to
  /// 1e-9 of the knot span): front() for y at or below the first value, back() for y at or
  /// above the last (the caller decides what a value beyond the curve means).
  double inverse(double y) const;
  double front() const { return x_.front(); }
  double back() const { return x_.back(); }
  const std::vector<double>& knots() const { return x_; }
  const std::vector<double>& values() const { return y_; }

  /// The slopes of the Hermite cubics at uniformly spaced knots (spacing 1), for interpolating
  /// sampled rows without building a curve object.
  static std::vector<double> uniformSlopes(const std::vector<double>& y);
  /// Evaluates the Hermite cubic between samples k and k+1 at fraction s in [0, 1].
  static double hermite(double y0, double y1, double d0, double d1, double h, double s);

 private:
  std::vector<double> x_, y_, d_;
};

}  // namespace octotrav::tactile
