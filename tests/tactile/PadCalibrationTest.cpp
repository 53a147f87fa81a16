#include "tactile_layer/PadCalibration.h"

#include <gtest/gtest.h>

#include "TactileTestSupport.h"

namespace octotrav::tactile {
namespace {

using test::fixtureCalibration;

PadInfo chassisPad() {
  PadInfo p;
  p.name = "chassis";
  p.kind = PadKind::kChassis;
  p.geometry = PadGeometry{15, 15, 0.405, 0.305};
  return p;
}

TEST(PadCalibration, ZonePressureIsTheWeightOverAQuarterOfThePad) {
  // 10.2 kg on 0.405 m x 0.305 m / 4 = 0.03088 m^2: 100.03 N / 0.03088 m^2 = 3.239 kPa.
  EXPECT_NEAR(PadCalibration::zonePressureKpa(10200), 3.2393, 1e-3);
  EXPECT_DOUBLE_EQ(PadCalibration::zonePressureKpa(0), 0.0);
}

TEST(PadCalibration, ReproducesTableIAtTheMeasuredWeights) {
  const PadCalibration cal = fixtureCalibration();
  ASSERT_EQ(cal.weightsG().size(), 10u);
  // Zone 11's averages: 0 41 67 80 88 95 98 101 103 106 at 0 .. 10.2 kg.
  const std::vector<double> z11 = {0, 41, 67, 80, 88, 95, 98, 101, 103, 106};
  const std::vector<double> w = {0, 1300, 2600, 3900, 5200, 6200, 7200, 8200, 9200, 10200};
  for (std::size_t k = 0; k < w.size(); ++k)
    EXPECT_NEAR(cal.pressureKpa(0, z11[k]), PadCalibration::zonePressureKpa(w[k]), 1e-12) << k;
  // Every zone at every measured weight, except the repeated top value of zone 21 (98 at 9.2 and
  // 10.2 kg), which keeps the lighter weight.
  for (int z = 0; z < PadCalibration::kZones; ++z) {
    for (std::size_t k = 0; k < w.size(); ++k) {
      const double raw = cal.zoneAverages(z)[k];
      if (k > 0 && raw == cal.zoneAverages(z)[k - 1]) continue;
      EXPECT_NEAR(cal.pressureKpa(z, raw), PadCalibration::zonePressureKpa(w[k]), 1e-12)
          << "zone " << PadCalibration::zoneNames()[z] << " weight " << w[k];
    }
  }
  EXPECT_NEAR(cal.pressureKpa(2, 98), PadCalibration::zonePressureKpa(9200), 1e-12);
}

TEST(PadCalibration, BetweenTheMeasuredWeightsItIsMonotoneWithoutOvershoot) {
  const PadCalibration cal = fixtureCalibration();
  for (int z = 0; z < PadCalibration::kZones; ++z) {
    const auto& raw = cal.zoneAverages(z);
    double last = -1;
    for (double r = 0; r <= raw.back(); r += 0.1) {
      const double p = cal.pressureKpa(z, r);
      EXPECT_GE(p, last - 1e-12) << "zone " << z << " raw " << r;
      last = p;
    }
    for (std::size_t k = 0; k + 1 < raw.size(); ++k) {
      if (raw[k + 1] == raw[k]) continue;
      const double mid = cal.pressureKpa(z, 0.5 * (raw[k] + raw[k + 1]));
      EXPECT_GT(mid, PadCalibration::zonePressureKpa(cal.weightsG()[k]));
      EXPECT_LT(mid, PadCalibration::zonePressureKpa(cal.weightsG()[k + 1]));
    }
  }
  // Zone 22 half way between 1.3 kg (22) and 2.6 kg (48): between 0.413 and 0.826 kPa.
  const double p = cal.pressureKpa(3, 35);
  EXPECT_GT(p, 0.4128);
  EXPECT_LT(p, 0.8257);
}

TEST(PadCalibration, ZonesCoverThePadAsDocumented) {
  EXPECT_EQ(PadCalibration::zonesOfCell(0, 0, 15, 15), std::vector<int>({0}));     // 11
  EXPECT_EQ(PadCalibration::zonesOfCell(0, 14, 15, 15), std::vector<int>({1}));    // 12
  EXPECT_EQ(PadCalibration::zonesOfCell(14, 0, 15, 15), std::vector<int>({2}));    // 21
  EXPECT_EQ(PadCalibration::zonesOfCell(14, 14, 15, 15), std::vector<int>({3}));   // 22
  EXPECT_EQ(PadCalibration::zonesOfCell(7, 0, 15, 15), std::vector<int>({0, 2}));  // centre row
  EXPECT_EQ(PadCalibration::zonesOfCell(7, 7, 15, 15), std::vector<int>({0, 1, 2, 3}));
}

TEST(PadCalibration, CalibratesAFrameWithForceAndSaturation) {
  const PadCalibration cal = fixtureCalibration();
  const PadInfo pad = chassisPad();
  ModuleFrame f;
  f.rows = f.cols = 15;
  f.raw.assign(225, 0.0);
  f.raw[0] = 67;           // zone 11 at 2.6 kg
  f.raw[14] = 149;         // zone 12, above its top (107): saturated
  f.raw[7 * 15 + 7] = 80;  // centre: mean of the four zones' curves
  const PressureMatrix m = cal.calibrate(f, pad);
  EXPECT_NEAR(m.at(0, 0), PadCalibration::zonePressureKpa(2600), 1e-12);
  EXPECT_EQ(m.saturated[0], 0);
  EXPECT_EQ(m.saturated[14], 1);
  EXPECT_NEAR(m.at(0, 14), PadCalibration::zonePressureKpa(10200), 1e-12);
  double mean = 0;
  for (int z = 0; z < 4; ++z) mean += cal.pressureKpa(z, 80) / 4;
  EXPECT_NEAR(m.at(7, 7), mean, 1e-12);
  // Force = pressure x (0.405 / 15) x (0.305 / 15) m^2.
  EXPECT_NEAR(m.force_n[0], m.at(0, 0) * 1e3 * 0.027 * (0.305 / 15), 1e-9);
  EXPECT_EQ(m.at(3, 3), 0.0);
}

TEST(PadCalibration, RefusesAFileThatIsNotTableI) {
  auto missing = PadCalibration::parseCsv("weight_g,zone11_avg\n0,0\n1,1\n", "t.csv");
  ASSERT_FALSE(missing.isOk());
  EXPECT_NE(missing.status().message().find("zone12_avg"), std::string::npos);
  auto falling = PadCalibration::parseCsv(
      "weight_g,zone11_avg,zone12_avg,zone21_avg,zone22_avg\n0,0,0,0,0\n1300,41,37,52,22\n"
      "2600,30,67,71,48\n",
      "t.csv");
  ASSERT_FALSE(falling.isOk());
  EXPECT_NE(falling.status().message().find("zone 11"), std::string::npos)
      << falling.status().message();
  auto nan = PadCalibration::parseCsv(
      "weight_g,zone11_avg,zone12_avg,zone21_avg,zone22_avg\n0,0,0,0,0\n1300,x,37,52,22\n",
      "t.csv");
  ASSERT_FALSE(nan.isOk());
  EXPECT_NE(nan.status().message().find("line 3"), std::string::npos) << nan.status().message();
  EXPECT_FALSE(PadCalibration::loadCsv(test::dataPath("no_such.csv")).isOk());
}

TEST(PadCalibration, TheRobotConfigNamesTheCalibrationFile) {
  const RobotParams p = test::shippedParams();
  ASSERT_FALSE(p.calibration_path.empty());
  auto cal = PadCalibration::loadCsv(p.calibration_path);
  ASSERT_TRUE(cal.isOk()) << cal.status().message();
  EXPECT_NEAR(cal->pressureKpa(0, 106), fixtureCalibration().pressureKpa(0, 106), 1e-12);
}

}  // namespace
}  // namespace octotrav::tactile
