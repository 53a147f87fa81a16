#include "tactile_layer/PressureInterpolator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace octotrav::tactile {
namespace {

const InterpolationMethod kAll[] = {InterpolationMethod::kNearest, InterpolationMethod::kLinear,
                                    InterpolationMethod::kCubic};

template <typename F>
std::vector<double> sample(int rows, int cols, F f) {
  std::vector<double> v;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) v.push_back(f(r, c));
  return v;
}

TEST(PressureInterpolator, QueryGridHasQuarterSpacing) {
  const RefinedGrid g = PressureInterpolator::refine(std::vector<double>(225, 1.0), 15, 15,
                                                     InterpolationMethod::kCubic);
  EXPECT_EQ(g.rows, 57);  // 14 intervals x 4 + 1
  EXPECT_EQ(g.cols, 57);
  const RefinedGrid f = PressureInterpolator::refine(std::vector<double>(16, 1.0), 4, 4,
                                                     InterpolationMethod::kLinear);
  EXPECT_EQ(f.rows, 13);
  EXPECT_EQ(f.cols, 13);
}

TEST(PressureInterpolator, AllMethodsReproduceTheSamplesAtTheContactPoints) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 3.0);
  const std::vector<double> s = sample(15, 15, [&](int, int) { return u(rng); });
  for (auto m : kAll) {
    const RefinedGrid g = PressureInterpolator::refine(s, 15, 15, m);
    for (int r = 0; r < 15; ++r)
      for (int c = 0; c < 15; ++c)
        EXPECT_NEAR(g.at(4 * r, 4 * c), s[static_cast<std::size_t>(r * 15 + c)], 1e-12)
            << interpolationMethodName(m) << " " << r << "," << c;
  }
}

TEST(PressureInterpolator, LinearAndCubicAreExactOnAPlane) {
  auto plane = [](double r, double c) { return 1.0 + 0.3 * r - 0.2 * c; };
  const std::vector<double> s = sample(15, 15, plane);
  for (auto m : {InterpolationMethod::kLinear, InterpolationMethod::kCubic}) {
    const RefinedGrid g = PressureInterpolator::refine(s, 15, 15, m);
    for (int i = 0; i < g.rows; ++i)
      for (int j = 0; j < g.cols; ++j) ASSERT_NEAR(g.at(i, j), plane(i / 4.0, j / 4.0), 1e-12);
  }
}

TEST(PressureInterpolator, NearestTakesTheNearestContactPoint) {
  const std::vector<double> s = {0, 1, 2, 3};  // one row
  const RefinedGrid g = PressureInterpolator::refine(s, 1, 4, InterpolationMethod::kNearest);
  ASSERT_EQ(g.cols, 13);
  const std::vector<double> expect = {0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3};  // ties go up
  for (int j = 0; j < 13; ++j) EXPECT_EQ(g.at(0, j), expect[static_cast<std::size_t>(j)]) << j;
}

TEST(PressureInterpolator, CubicBeatsLinearOnASmoothSurface) {
  auto f = [](double r, double c) {
    return 2.0 + std::sin(0.35 * r) * std::cos(0.3 * c) + 0.02 * r * c;
  };
  const std::vector<double> s = sample(15, 15, f);
  double err_lin = 0, err_cub = 0;
  const RefinedGrid lin = PressureInterpolator::refine(s, 15, 15, InterpolationMethod::kLinear);
  const RefinedGrid cub = PressureInterpolator::refine(s, 15, 15, InterpolationMethod::kCubic);
  for (int i = 0; i < lin.rows; ++i)
    for (int j = 0; j < lin.cols; ++j) {
      const double truth = f(i / 4.0, j / 4.0);
      err_lin += std::pow(lin.at(i, j) - truth, 2);
      err_cub += std::pow(cub.at(i, j) - truth, 2);
    }
  const double n = lin.rows * lin.cols;
  err_lin = std::sqrt(err_lin / n);
  err_cub = std::sqrt(err_cub / n);
  EXPECT_LT(err_cub, 0.5 * err_lin) << "rms linear " << err_lin << " cubic " << err_cub;
}

TEST(PressureInterpolator, CubicDoesNotOvershootAtAStep) {
  // A load edge: 0 kPa on one side, 3 kPa on the other. docs/tactile.md: the cubic never leaves
  // the range of the four contact points around a query point, so the overshoot is 0.
  const std::vector<double> s =
      sample(15, 15, [](int r, int c) { return c >= 7 && r >= 5 ? 3.0 : 0.0; });
  const RefinedGrid g = PressureInterpolator::refine(s, 15, 15, InterpolationMethod::kCubic);
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      const int r0 = std::min(i / 4, 13), c0 = std::min(j / 4, 13);
      double lo = 1e9, hi = -1e9;
      for (int dr = 0; dr <= 1; ++dr)
        for (int dc = 0; dc <= 1; ++dc) {
          const double v = s[static_cast<std::size_t>((r0 + dr) * 15 + c0 + dc)];
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      ASSERT_GE(g.at(i, j), lo - 1e-12) << i << "," << j;
      ASSERT_LE(g.at(i, j), hi + 1e-12) << i << "," << j;
    }
  }
  // Flat on both sides of the edge, where a natural spline or Catmull-Rom would ring.
  EXPECT_EQ(g.at(40, 4), 0.0);
  EXPECT_EQ(g.at(40, 54), 3.0);
}

TEST(PressureInterpolator, ParsesMethodNames) {
  EXPECT_EQ(*parseInterpolationMethod("cubic"), InterpolationMethod::kCubic);
  EXPECT_EQ(*parseInterpolationMethod("nearest"), InterpolationMethod::kNearest);
  auto bad = parseInterpolationMethod("spline");
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.status().message().find("spline"), std::string::npos);
}

}  // namespace
}  // namespace octotrav::tactile
