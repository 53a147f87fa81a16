#include "tactile_layer/MonotoneCurve.h"

#include <gtest/gtest.h>

namespace octotrav::tactile {
namespace {

TEST(MonotoneCurve, PassesThroughKnotsAndIsExactOnALine) {
  auto c = MonotoneCurve::fit({0, 1, 3, 4}, {1, 3, 7, 9});  // y = 2x + 1
  ASSERT_TRUE(c.isOk());
  for (double x = 0; x <= 4; x += 0.125) EXPECT_NEAR((*c)(x), 2 * x + 1, 1e-12) << x;
}

TEST(MonotoneCurve, NeverLeavesTheIntervalBetweenTwoKnots) {
  // A saturating response like Table I's: steep first, then nearly flat.
  const std::vector<double> x = {0, 22, 48, 64, 73, 80, 85, 91, 94, 97};
  const std::vector<double> y = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  auto c = MonotoneCurve::fit(x, y);
  ASSERT_TRUE(c.isOk());
  double last = -1;
  for (double v = 0; v <= 97; v += 0.05) {
    const double p = (*c)(v);
    EXPECT_GE(p, last - 1e-12) << v;
    last = p;
  }
  for (std::size_t k = 0; k + 1 < x.size(); ++k)
    for (double s = 0; s <= 1; s += 0.01) {
      const double p = (*c)(x[k] + s * (x[k + 1] - x[k]));
      EXPECT_GE(p, y[k] - 1e-12);
      EXPECT_LE(p, y[k + 1] + 1e-12);
    }
}

TEST(MonotoneCurve, RefusesBadKnots) {
  EXPECT_FALSE(MonotoneCurve::fit({0}, {0}).isOk());
  EXPECT_FALSE(MonotoneCurve::fit({0, 1}, {0}).isOk());
  auto c = MonotoneCurve::fit({0, 2, 2}, {0, 1, 2});
  ASSERT_FALSE(c.isOk());
  EXPECT_NE(c.status().message().find("strictly increasing"), std::string::npos);
}

}  // namespace
}  // namespace octotrav::tactile
