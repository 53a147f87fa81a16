#include "tactile_layer/FrameValidator.h"

#include <gtest/gtest.h>

#include "TactileTestSupport.h"

namespace octotrav::tactile {
namespace {

class FrameValidatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    params_ = test::shippedParams();
    auto reg = ModuleRegistry::fromParams(params_);
    ASSERT_TRUE(reg.isOk()) << reg.status().message();
    registry_ = reg.value();
  }
  RobotParams params_;
  ModuleRegistry registry_;
};

TEST_F(FrameValidatorTest, KnowsTheConfiguredModulesByTheirIds) {
  ASSERT_EQ(registry_.pads().size(), 9u);
  const PadInfo* chassis = registry_.findByName("chassis");
  ASSERT_NE(chassis, nullptr);
  EXPECT_EQ(chassis->geometry.rows, 15);
  EXPECT_EQ(chassis->geometry.cols, 15);
  const PadInfo* fl = registry_.findByName("fl_bottom");
  ASSERT_NE(fl, nullptr);
  EXPECT_EQ(fl->flipper, "fl");
  EXPECT_EQ(fl->side, PadSide::kBottom);
  EXPECT_EQ(fl->geometry.cells(), 16);
  // MAC addresses compare case-insensitively.
  std::string upper = chassis->id;
  for (auto& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  EXPECT_EQ(registry_.find(upper), chassis);
}

TEST_F(FrameValidatorTest, AcceptsAGoodFrame) {
  const FrameValidator v(registry_);
  const FrameCheck c = v.checkModule(test::uniformFrame(params_, "chassis", 1.0, 50));
  EXPECT_NE(c.pad, nullptr);
  EXPECT_TRUE(c.status.isOk());
}

TEST_F(FrameValidatorTest, RefusesAFrameOfTheWrongSize) {
  const FrameValidator v(registry_);
  ModuleFrame f = test::uniformFrame(params_, "chassis", 1.0, 50);
  f.rows = 4;
  f.cols = 4;
  f.raw.resize(16);
  const FrameCheck c = v.checkModule(f);
  EXPECT_EQ(c.pad, nullptr);
  EXPECT_EQ(c.refusal, Refusal::kWrongSize);
  EXPECT_NE(c.status.message().find("wrong size 4 x 4"), std::string::npos) << c.status.message();
  EXPECT_NE(c.status.message().find("expected 15 x 15"), std::string::npos);
  // Values that do not fill the declared size are the wrong size too.
  ModuleFrame g = test::uniformFrame(params_, "fl_top", 1.0, 50);
  g.raw.pop_back();
  EXPECT_EQ(v.checkModule(g).refusal, Refusal::kWrongSize);
}

TEST_F(FrameValidatorTest, RefusesAFrameFromAnUnknownModule) {
  const FrameValidator v(registry_);
  ModuleFrame f = test::uniformFrame(params_, "chassis", 1.0, 50);
  f.module_id = "de:ad:be:ef:00:00";
  const FrameCheck c = v.checkModule(f);
  EXPECT_EQ(c.pad, nullptr);
  EXPECT_EQ(c.refusal, Refusal::kUnknownModule);
  EXPECT_NE(c.status.message().find("de:ad:be:ef:00:00"), std::string::npos);
  EXPECT_NE(c.status.message().find("unknown module id"), std::string::npos) << c.status.message();
}

TEST_F(FrameValidatorTest, RefusesValuesOutOfTheSensorRange) {
  const FrameValidator v(registry_);
  ModuleFrame f = test::uniformFrame(params_, "chassis", 1.0, 50);
  f.raw[15 + 2] = 300;
  const FrameCheck c = v.checkModule(f);
  EXPECT_EQ(c.refusal, Refusal::kValueOutOfRange);
  EXPECT_NE(c.status.message().find("(row 1, col 2)"), std::string::npos) << c.status.message();
  f.raw[15 + 2] = -1;
  EXPECT_EQ(v.checkModule(f).refusal, Refusal::kValueOutOfRange);
  f.raw[15 + 2] = std::nan("");
  EXPECT_EQ(v.checkModule(f).refusal, Refusal::kValueOutOfRange);
}

TEST_F(FrameValidatorTest, RefusesTheModuleWhoseStampIsFarFromTheOthers) {
  const FrameValidator v(registry_);
  RobotFrame frame;
  frame.modules.push_back(test::uniformFrame(params_, "chassis", 10.00, 50));
  frame.modules.push_back(test::uniformFrame(params_, "fl_bottom", 10.02, 50));
  frame.modules.push_back(test::uniformFrame(params_, "fr_bottom", 10.01, 50));
  frame.modules.push_back(test::uniformFrame(params_, "bl_bottom", 13.0, 50));
  const auto checks = v.check(frame);
  ASSERT_EQ(checks.size(), 4u);
  EXPECT_NE(checks[0].pad, nullptr);
  EXPECT_NE(checks[1].pad, nullptr);
  EXPECT_NE(checks[2].pad, nullptr);
  EXPECT_EQ(checks[3].refusal, Refusal::kStampOutlier);
  EXPECT_NE(checks[3].status.message().find("bl_bottom"), std::string::npos);
  RefusalCounts counts;
  for (const auto& c : checks) counts.add(c.refusal);
  EXPECT_EQ(counts.stamp_outlier, 1u);
  EXPECT_EQ(counts.total(), 1u);
}

TEST(ModuleRegistry, RefusesABadModuleList) {
  RobotParams p;
  p.tactile_modules.push_back({"aa:00", "chassis", "chassis_pad", 15, 15, 0.405, 0.305});
  p.tactile_modules.push_back({"AA:00", "fl_top", "fl_top_pad", 4, 4, 0.15, 0.05});
  auto r = ModuleRegistry::fromParams(p);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.status().message().find("id used by two modules"), std::string::npos);
  p.tactile_modules[1] = {"bb:00", "fx_top", "fx_top_pad", 4, 4, 0.15, 0.05};
  r = ModuleRegistry::fromParams(p);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.status().message().find("fx_top"), std::string::npos);
}

}  // namespace
}  // namespace octotrav::tactile
