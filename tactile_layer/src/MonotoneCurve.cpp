#include "tactile_layer/MonotoneCurve.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace octotrav::tactile {
namespace {

// Slopes at the knots: 0 at a local extremum or flat piece, else the weighted harmonic mean of
// the neighbouring secants (satisfies the Fritsch-Carlson monotonicity condition); the end
// slopes are the end secants, which keeps straight lines exact.
std::vector<double> slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  std::vector<double> h(n - 1), delta(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    delta[k] = (y[k + 1] - y[k]) / h[k];
  }
  d[0] = delta[0];
  d[n - 1] = delta[n - 2];
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (delta[k - 1] * delta[k] <= 0.0) {
      d[k] = 0.0;
    } else {
      const double w1 = 2.0 * h[k] + h[k - 1];
      const double w2 = h[k] + 2.0 * h[k - 1];
      d[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
    }
  }
  return d;
}

}  // namespace

Result<MonotoneCurve> MonotoneCurve::fit(const std::vector<double>& x,
                                         const std::vector<double>& y) {
  if (x.size() != y.size())
    return Status::invalid("MonotoneCurve::fit: " + std::to_string(x.size()) + " knots but " +
                           std::to_string(y.size()) + " values");
  if (x.size() < 2) return Status::invalid("MonotoneCurve::fit: fewer than two knots");
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k]) || !std::isfinite(y[k]))
      return Status::invalid("MonotoneCurve::fit: knot " + std::to_string(k) + " is not finite");
    if (k > 0 && !(x[k] > x[k - 1]))
      return Status::invalid("MonotoneCurve::fit: knots not strictly increasing at knot " +
                             std::to_string(k));
  }
  MonotoneCurve c;
  c.x_ = x;
  c.y_ = y;
  c.d_ = slopes(x, y);
  return c;
}

double MonotoneCurve::hermite(double y0, double y1, double d0, double d1, double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * h * d0 + (-2 * s3 + 3 * s2) * y1 +
         (s3 - s2) * h * d1;
}

double MonotoneCurve::operator()(double x) const {
  if (x_.empty()) return 0.0;
  if (x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const std::size_t k = static_cast<std::size_t>(it - x_.begin()) - 1;
  const double h = x_[k + 1] - x_[k];
  return hermite(y_[k], y_[k + 1], d_[k], d_[k + 1], h, (x - x_[k]) / h);
}

double MonotoneCurve::inverse(double y) const {
  if (x_.empty()) return 0.0;
  if (y <= y_.front()) return x_.front();
  if (y >= y_.back()) return x_.back();
  // The curve is monotone, so bisection converges on the one crossing; a flat stretch at y
  // gives its left end.
  double lo = x_.front(), hi = x_.back();
  const double tol = 1e-9 * (x_.back() - x_.front());
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    if ((*this)(mid) >= y) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

std::vector<double> MonotoneCurve::uniformSlopes(const std::vector<double>& y) {
  std::vector<double> x(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) x[i] = static_cast<double>(i);
  return slopes(x, y);
}

}  // namespace octotrav::tactile
