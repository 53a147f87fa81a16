#include "tactile_layer/PressureRenderer.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <fstream>

#include "TactileTestSupport.h"
#include "TempDir.h"
#include "tactile_layer/ContactKinematics.h"

namespace octotrav::tactile {
namespace {

class PressureRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    params_ = test::shippedParams();
    auto reg = ModuleRegistry::fromParams(params_);
    ASSERT_TRUE(reg.isOk());
    registry_ = reg.value();
    auto k = ContactKinematics::create(test::shippedModel(params_), registry_);
    ASSERT_TRUE(k.isOk()) << k.status().message();
    kin_ = std::make_unique<ContactKinematics>(std::move(k.value()));
    cal_ = test::fixtureCalibration();
    // Chassis: zero but for one hot contact point at (3, 4) (zone 11: 106 = 10.2 kg, 3.24 kPa);
    // fl bottom pad loaded evenly at raw 90, fl top pad empty.
    ModuleFrame chassis = test::uniformFrame(params_, "chassis", 1.0, 0);
    chassis.raw[3 * 15 + 4] = 106;
    frames_.emplace_back(registry_.findByName("chassis"), chassis);
    frames_.emplace_back(registry_.findByName("fl_bottom"),
                         test::uniformFrame(params_, "fl_bottom", 1.0, 90));
    frames_.emplace_back(registry_.findByName("fl_top"),
                         test::uniformFrame(params_, "fl_top", 1.0, 0));
    robot_ =
        RobotPressure::build(frames_, cal_, InterpolationMethod::kCubic, std::nullopt, kin_.get());
  }

  RobotParams params_;
  ModuleRegistry registry_;
  std::unique_ptr<ContactKinematics> kin_;
  PadCalibration cal_;
  std::vector<std::pair<const PadInfo*, ModuleFrame>> frames_;
  RobotPressure robot_;
};

std::array<int, 3> pixel(cairo_surface_t* s, int u, int v) {
  const unsigned char* d = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  const uint32_t px = *reinterpret_cast<const uint32_t*>(d + v * stride + 4 * u);
  return {static_cast<int>((px >> 16) & 0xff), static_cast<int>((px >> 8) & 0xff),
          static_cast<int>(px & 0xff)};
}

std::array<int, 3> asInts(const std::array<uint8_t, 3>& c) { return {c[0], c[1], c[2]}; }

TEST_F(PressureRendererTest, ShowsTheGroundSideOfEachFlipperInItsPlace) {
  ASSERT_EQ(robot_.pads.size(), 2u);  // chassis and fl (bottom: it carries the force)
  EXPECT_EQ(robot_.pads[0].pad.name, "chassis");
  EXPECT_EQ(robot_.pads[1].pad.name, "fl_bottom");
  // fl's pad centre, flipper stretched out: 0.25 + 0.15 ahead, 0.29 left of base_link.
  const PlanRect& r = robot_.pads[1].place;
  EXPECT_NEAR(0.5 * (r.x0 + r.x1), 0.40, 1e-9);
  EXPECT_NEAR(0.5 * (r.y0 + r.y1), 0.29, 1e-9);
  EXPECT_NEAR(r.x1 - r.x0, 0.15, 1e-9);
  // The chassis pad is rolled by pi: its +y points right.
  EXPECT_EQ(robot_.pads[0].sign_y, -1.0);
}

TEST_F(PressureRendererTest, WritesTheRobotPictureWithColoursAtKnownCells) {
  const octotrav::test::TempDir tmp;
  const std::string dir = tmp.str();
  const std::string path = dir + "/pressure.png";
  PressureRenderer::Config config;
  ASSERT_TRUE(PressureRenderer::writeRobotPng(robot_, path, config).isOk());
  const RobotImageLayout L = PressureRenderer::robotLayout(robot_, config);
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(s), L.width);
  EXPECT_EQ(cairo_image_surface_get_height(s), L.height);
  // Pads span x -0.2025 .. 0.475 and y -0.1525 .. 0.315 at 1 px/mm, plus margins and scale.
  EXPECT_EQ(L.width, 468 + 100 + 130);
  EXPECT_EQ(L.height, 678 + 100 + 40);
  EXPECT_EQ(L.scale_max_kpa, 5.0);  // max 3.24 kPa rounded up to 1, 2 or 5 x 10^k

  const PadPressure& chassis = robot_.pads[0];
  auto at = [&](const PadPressure& p, int i, int j) {
    return pixel(s, static_cast<int>(L.u(p.nodeY(j))), static_cast<int>(L.v(p.nodeX(i))));
  };
  // The hot contact point (3, 4) is refined node (12, 16).
  const double hot = chassis.refined.at(12, 16);
  EXPECT_NEAR(hot, PadCalibration::zonePressureKpa(10200), 1e-9);
  EXPECT_EQ(at(chassis, 12, 16), asInts(PressureRenderer::colour(hot / 5.0)));
  // A contact point far from it carries nothing: the colour of 0 kPa.
  EXPECT_EQ(at(chassis, 48, 48), asInts(PressureRenderer::colour(0.0)));
  const PadPressure& fl = robot_.pads[1];
  EXPECT_EQ(at(fl, 6, 6), asInts(PressureRenderer::colour(fl.refined.at(6, 6) / 5.0)));
  EXPECT_NE(at(fl, 6, 6), at(chassis, 48, 48));
  // Background white in the corner; the colour scale's top is red.
  EXPECT_EQ(pixel(s, 2, 2), (std::array<int, 3>{255, 255, 255}));
  cairo_surface_destroy(s);
}

TEST_F(PressureRendererTest, WritesTheProfileSectionAsDataAndPicture) {
  const ProfileSection prof = ProfileSection::compute(robot_);
  // Left: the left half of the chassis (y > 0) and fl; right: the chassis' right half only.
  ASSERT_FALSE(prof.left.x_m.empty());
  ASSERT_EQ(prof.right.x_m.size(), 57u);
  EXPECT_EQ(prof.left.x_m.size(), 57u + 13u);
  EXPECT_EQ(prof.left.segment.back(), "fl_bottom");
  for (std::size_t k = 1; k < prof.left.x_m.size(); ++k)
    EXPECT_GT(prof.left.x_m[k], prof.left.x_m[k - 1]);  // back to front
  // Contact point (3, 4) of the rolled pad lies at y = -(4 + 0.5) * 0.305 / 15 + 0.1525 > 0:
  // on the left side, at x = (3 + 0.5) * 0.027 - 0.2025.
  double left_max = 0, right_max = 0;
  for (double v : prof.left.max_kpa) left_max = std::max(left_max, v);
  for (double v : prof.right.max_kpa) right_max = std::max(right_max, v);
  EXPECT_NEAR(left_max, PadCalibration::zonePressureKpa(10200), 1e-9);
  EXPECT_EQ(right_max, 0.0);
  EXPECT_NE(prof.toCsv().find("left,chassis,"), std::string::npos);

  const octotrav::test::TempDir tmp;
  const std::string path = tmp.str() + "/profile.png";
  ASSERT_TRUE(PressureRenderer::writeProfilePng(prof, path).isOk());
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(s), PressureRenderer::kProfileWidth);
  EXPECT_EQ(cairo_image_surface_get_height(s), PressureRenderer::kProfileHeight);
  int red = 0;
  for (int v = 0; v < PressureRenderer::kProfileHeight; ++v)
    for (int u = 0; u < PressureRenderer::kProfileWidth; ++u) {
      const auto p = pixel(s, u, v);
      if (p[0] > 150 && p[1] < 80 && p[2] < 80) ++red;
    }
  EXPECT_GT(red, 200);  // the left curves are drawn
  cairo_surface_destroy(s);
}

TEST(PressureRendererColour, ScaleRunsFromBlueToRed) {
  EXPECT_EQ(PressureRenderer::colour(0.0), (std::array<uint8_t, 3>{0, 0, 130}));
  EXPECT_EQ(PressureRenderer::colour(1.0), (std::array<uint8_t, 3>{200, 0, 0}));
  EXPECT_EQ(PressureRenderer::colour(0.5), (std::array<uint8_t, 3>{0, 200, 100}));
  EXPECT_EQ(PressureRenderer::niceScale(3.24), 5.0);
  EXPECT_EQ(PressureRenderer::niceScale(0.0), 1.0);
  EXPECT_EQ(PressureRenderer::niceScale(12.0), 20.0);
}

TEST(PressureRendererErrors, RefusesAnUnwritablePath) {
  RobotPressure empty;
  EXPECT_FALSE(PressureRenderer::writeRobotPng(empty, "x.png", {}).isOk());
  ProfileSection p;
  const Status s = PressureRenderer::writeProfilePng(p, "/nonexistent_dir_xyz/profile.png");
  ASSERT_FALSE(s.isOk());
  EXPECT_NE(s.message().find("/nonexistent_dir_xyz/profile.png"), std::string::npos);
}

}  // namespace
}  // namespace octotrav::tactile
