#include "tactile_layer/PressureInterpolator.h"

#include <algorithm>
#include <cmath>

#include "tactile_layer/MonotoneCurve.h"

namespace octotrav::tactile {

Result<InterpolationMethod> parseInterpolationMethod(const std::string& name) {
  if (name == "nearest") return InterpolationMethod::kNearest;
  if (name == "linear") return InterpolationMethod::kLinear;
  if (name == "cubic") return InterpolationMethod::kCubic;
  return Status::invalid("unknown interpolation method '" + name +
                         "' (expected nearest, linear or cubic)");
}

const char* interpolationMethodName(InterpolationMethod m) {
  switch (m) {
    case InterpolationMethod::kNearest:
      return "nearest";
    case InterpolationMethod::kLinear:
      return "linear";
    case InterpolationMethod::kCubic:
      return "cubic";
  }
  return "?";
}

double RefinedGrid::max() const {
  return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}

namespace {

// Refines one line of n samples to (n - 1) * s + 1 values.
std::vector<double> refineLine(const std::vector<double>& y, int s, InterpolationMethod method) {
  const int n = static_cast<int>(y.size());
  if (n <= 1) return y;
  const int m = (n - 1) * s + 1;
  std::vector<double> out(static_cast<std::size_t>(m));
  std::vector<double> d;
  if (method == InterpolationMethod::kCubic) d = MonotoneCurve::uniformSlopes(y);
  for (int i = 0; i < m; ++i) {
    const int k = std::min(i / s, n - 2);
    const double f = static_cast<double>(i - k * s) / s;  // 0..1 within interval k
    const auto ku = static_cast<std::size_t>(k);
    switch (method) {
      case InterpolationMethod::kNearest:
        out[static_cast<std::size_t>(i)] = f < 0.5 ? y[ku] : y[ku + 1];
        break;
      case InterpolationMethod::kLinear:
        out[static_cast<std::size_t>(i)] = (1.0 - f) * y[ku] + f * y[ku + 1];
        break;
      case InterpolationMethod::kCubic:
        out[static_cast<std::size_t>(i)] =
            f == 0.0
                ? y[ku]
                : (f == 1.0 ? y[ku + 1]
                            : MonotoneCurve::hermite(y[ku], y[ku + 1], d[ku], d[ku + 1], 1.0, f));
        break;
    }
  }
  return out;
}

}  // namespace

RefinedGrid PressureInterpolator::refine(const std::vector<double>& samples, int rows, int cols,
                                         InterpolationMethod method, int subdivisions) {
  RefinedGrid g;
  g.subdivisions = std::max(1, subdivisions);
  const int s = g.subdivisions;
  if (rows <= 0 || cols <= 0 || samples.size() != static_cast<std::size_t>(rows * cols)) return g;
  // Separable: along each sample row first (x = row index, y = column index), then along each
  // refined column. Bilinear and nearest are separable too, so one code path serves all three.
  const int rc = cols > 1 ? (cols - 1) * s + 1 : 1;
  std::vector<std::vector<double>> across(static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    std::vector<double> line(samples.begin() + r * cols, samples.begin() + (r + 1) * cols);
    across[static_cast<std::size_t>(r)] = refineLine(line, s, method);
  }
  g.rows = rows > 1 ? (rows - 1) * s + 1 : 1;
  g.cols = rc;
  g.values.assign(static_cast<std::size_t>(g.rows * g.cols), 0.0);
  for (int j = 0; j < rc; ++j) {
    std::vector<double> line(static_cast<std::size_t>(rows));
    for (int r = 0; r < rows; ++r)
      line[static_cast<std::size_t>(r)] =
          across[static_cast<std::size_t>(r)][static_cast<std::size_t>(j)];
    const std::vector<double> down = refineLine(line, s, method);
    for (int i = 0; i < g.rows; ++i)
      g.values[static_cast<std::size_t>(i * g.cols + j)] = down[static_cast<std::size_t>(i)];
  }
  return g;
}

}  // namespace octotrav::tactile
