#include "server/ros2/PointCloudDecoder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace octotrav::ros2 {
namespace {

/// Packs points into a layout: x, y, z at the given offsets, filler bytes elsewhere.
struct Layout {
  uint32_t point_step = 16;
  uint32_t ox = 0, oy = 4, oz = 8;
  bool big_endian = false;
};

void putFloat(std::vector<uint8_t>& d, std::size_t at, float v, bool big) {
  uint8_t b[4];
  std::memcpy(b, &v, 4);  // the test host is little-endian (checked below)
  for (int i = 0; i < 4; ++i) d[at + i] = big ? b[3 - i] : b[i];
}

PointCloudIn makeCloud(const std::vector<std::array<float, 3>>& pts, const Layout& l,
                       std::vector<uint8_t>& data, uint32_t height = 1) {
  PointCloudIn c;
  c.height = height;
  c.width = static_cast<uint32_t>(pts.size() / height);
  c.point_step = l.point_step;
  c.row_step = c.width * l.point_step;
  c.is_bigendian = l.big_endian;
  c.fields = {{"x", l.ox, kFloat32, 1}, {"y", l.oy, kFloat32, 1}, {"z", l.oz, kFloat32, 1}};
  data.assign(static_cast<std::size_t>(c.row_step) * height, 0xAB);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    putFloat(data, i * l.point_step + l.ox, pts[i][0], l.big_endian);
    putFloat(data, i * l.point_step + l.oy, pts[i][1], l.big_endian);
    putFloat(data, i * l.point_step + l.oz, pts[i][2], l.big_endian);
  }
  c.data = data.data();
  c.size = data.size();
  return c;
}

const std::vector<std::array<float, 3>> kPts = {
    {1.f, 2.f, 3.f}, {-0.5f, 0.25f, -1.f}, {10.f, -20.f, 0.125f}, {0.f, 0.f, 7.f}};

void expectPoints(const DecodedCloud& d, const std::vector<std::array<float, 3>>& pts) {
  ASSERT_EQ(d.xyz.size(), 3 * pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(d.xyz[3 * i + a], pts[i][a]) << i << "," << a;
  }
}

TEST(PointCloudDecoder, HostIsLittleEndian) {
  const uint16_t one = 1;
  uint8_t b;
  std::memcpy(&b, &one, 1);
  ASSERT_EQ(b, 1) << "the layouts of these tests are written for a little-endian host";
}

TEST(PointCloudDecoder, PackedXyz) {
  std::vector<uint8_t> data;
  Layout l;
  l.point_step = 12;
  auto r = decodePointCloud(makeCloud(kPts, l, data), 1000);
  ASSERT_TRUE(r) << r.status().message();
  expectPoints(r.value(), kPts);
  EXPECT_EQ(r->points, 4u);
  EXPECT_EQ(r->nonfinite, 0u);
}

TEST(PointCloudDecoder, OtherFieldsAndOrderAreSkipped) {
  // An Ouster-like point: intensity first, then z, x, y at odd places, a ring and padding.
  std::vector<uint8_t> data;
  Layout l;
  l.point_step = 32;
  l.oz = 4;
  l.ox = 12;
  l.oy = 20;
  PointCloudIn c = makeCloud(kPts, l, data);
  c.fields.insert(c.fields.begin(), {"intensity", 0, kFloat32, 1});
  c.fields.push_back({"ring", 24, kUint16, 1});
  c.fields.push_back({"t", 8, kFloat64, 1});  // not ours: its type does not matter
  auto r = decodePointCloud(c, 1000);
  ASSERT_TRUE(r) << r.status().message();
  expectPoints(r.value(), kPts);
}

TEST(PointCloudDecoder, BigEndian) {
  std::vector<uint8_t> data;
  Layout l;
  l.big_endian = true;
  auto r = decodePointCloud(makeCloud(kPts, l, data), 1000);
  ASSERT_TRUE(r) << r.status().message();
  expectPoints(r.value(), kPts);
  // The same bytes read as little-endian give other values: the flag is honoured.
  PointCloudIn wrong = makeCloud(kPts, l, data);
  wrong.is_bigendian = false;
  auto w = decodePointCloud(wrong, 1000);
  ASSERT_TRUE(w);
  EXPECT_NE(w->xyz[0], 1.f);
}

TEST(PointCloudDecoder, OrganisedWithRowPaddingAndNaN) {
  std::vector<std::array<float, 3>> pts = kPts;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  pts[1] = {nan, nan, nan};
  std::vector<uint8_t> data;
  Layout l;
  PointCloudIn c = makeCloud(pts, l, data, 2);  // 2 rows of 2
  // Rows padded to 40 bytes: rebuild the data with the gap.
  std::vector<uint8_t> padded(80, 0xCD);
  std::memcpy(padded.data(), data.data(), 32);
  std::memcpy(padded.data() + 40, data.data() + 32, 32);
  c.row_step = 40;
  c.data = padded.data();
  c.size = padded.size();
  auto r = decodePointCloud(c, 1000);
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_EQ(r->points, 4u);
  EXPECT_EQ(r->nonfinite, 1u);
  EXPECT_TRUE(std::isnan(r->xyz[3]));  // kept: the map service drops and counts it
  EXPECT_EQ(r->xyz[6], 10.f);          // first point of the second row, after the padding
  EXPECT_EQ(r->xyz[11], 7.f);
}

TEST(PointCloudDecoder, EmptyCloudIsEmpty) {
  std::vector<uint8_t> data;
  auto r = decodePointCloud(makeCloud({}, Layout{}, data, 1), 1000);
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_TRUE(r->xyz.empty());
}

void expectRefused(const PointCloudIn& c, const std::string& needle) {
  auto r = decodePointCloud(c, 1000);
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find(needle), std::string::npos) << r.status().message();
}

TEST(PointCloudDecoder, EmptyRowsAreRefusedNotWalked) {
  // Found by fuzzing: width 0 and row_step 0 pass every size check (height x width = 0) and
  // the rows were walked one by one, 4e9 of them.
  std::vector<uint8_t> data;
  PointCloudIn c = makeCloud({}, Layout{}, data);
  c.height = 4000000000u;
  expectRefused(c, "height 4000000000 rows of width 0");
  c.height = 0;
  auto none = decodePointCloud(c, 1000);
  ASSERT_TRUE(none) << none.status().message();
  EXPECT_EQ(none->points, 0u);
}

TEST(PointCloudDecoder, UnusableLayoutsAreRefusedNamingTheProblem) {
  std::vector<uint8_t> data;
  PointCloudIn c = makeCloud(kPts, Layout{}, data);

  PointCloudIn no_z = c;
  no_z.fields.pop_back();
  expectRefused(no_z, "no field 'z' (fields: x, y)");

  PointCloudIn f64 = c;
  f64.fields[1].datatype = kFloat64;
  expectRefused(f64, "field 'y' is FLOAT64");

  PointCloudIn i16 = c;
  i16.fields[0].datatype = kInt16;
  expectRefused(i16, "field 'x' is INT16");

  PointCloudIn twice = c;
  twice.fields.push_back({"x", 12, kFloat32, 1});
  expectRefused(twice, "field 'x' appears twice");

  PointCloudIn outside = c;
  outside.fields[2].offset = 14;  // 14 + 4 > point_step 16
  expectRefused(outside, "field 'z' at offset 14");

  PointCloudIn short_data = c;
  short_data.size -= 1;
  expectRefused(short_data, "data has 63 bytes");

  PointCloudIn short_rows = c;
  short_rows.row_step = 60;
  expectRefused(short_rows, "row_step 60");

  PointCloudIn huge = c;
  huge.height = 100000;
  huge.width = 100000;
  expectRefused(huge, "10000000000 points");
}

// Arbitrary layouts and sizes (a fixed seed): each is refused or read inside its data, with
// one x, y, z per point. The data is a buffer of exactly `size` bytes, so that a read past it
// is caught by the sanitizers.
TEST(PointCloudDecoder, ArbitraryLayoutsAreRefusedOrReadInsideTheData) {
  std::mt19937 rng(7);
  auto pick = [&](uint32_t lo, uint32_t hi) {
    return std::uniform_int_distribution<uint32_t>(lo, hi)(rng);
  };
  int read = 0;
  for (int i = 0; i < 3000; ++i) {
    PointCloudIn c;
    c.height = pick(0, 4);
    c.width = pick(0, 6);
    c.point_step = pick(0, 24);
    c.row_step = pick(0, 1) ? c.width * c.point_step + pick(0, 8) : pick(0, 160);
    c.is_bigendian = pick(0, 1);
    for (const char* name : {"x", "y", "z"}) {
      if (pick(0, 20) == 0) continue;  // sometimes missing
      // Mostly inside the point and FLOAT32 x 1, sometimes not.
      const uint32_t offset =
          pick(0, 3) == 0 || c.point_step < 4 ? pick(0, 24) : pick(0, c.point_step - 4);
      const uint8_t type = static_cast<uint8_t>(pick(0, 9) == 0 ? pick(0, 9) : 7);
      c.fields.push_back({name, offset, type, pick(0, 9) == 0 ? 0u : 1u});
    }
    const std::size_t size = pick(0, 1) ? std::size_t{c.row_step} * c.height : pick(0, 200);
    std::vector<uint8_t> data(size);
    for (auto& b : data) b = static_cast<uint8_t>(pick(0, 255));
    c.data = data.data();
    c.size = data.size();
    auto r = decodePointCloud(c, 1000);
    if (!r) {
      EXPECT_EQ(r.status().message().rfind("PointCloud2", 0), 0u) << r.status().message();
      continue;
    }
    ++read;
    EXPECT_EQ(r->xyz.size(), 3u * c.height * c.width);
  }
  EXPECT_GT(read, 300) << "the cases should include readable layouts";
}

// How long decoding takes, printed for the record (not a pass/fail criterion).
TEST(PointCloudDecoder, Throughput) {
  const std::size_t n = 131072;  // 128 x 1024, an OS1-128 revolution
  std::vector<std::array<float, 3>> pts(n);
  for (std::size_t i = 0; i < n; ++i) pts[i] = {0.001f * i, -0.002f * i, 0.5f};
  std::vector<uint8_t> data;
  Layout l;
  l.point_step = 48;
  PointCloudIn c = makeCloud(pts, l, data, 128);
  // The best of five: the machine is shared, the best run is the decoder's own cost.
  double ms = 1e9, first_ms = 0;
  for (int run = 0; run < 5; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    auto r = decodePointCloud(c, n);
    const double run_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (run == 0) first_ms = run_ms;  // with the page faults of a fresh output buffer
    ms = std::min(ms, run_ms);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->xyz[3 * (n - 1)], pts[n - 1][0]);
  }
  std::printf("decoded %zu points (point_step 48, 128 rows): first %.2f ms, best of 5 %.2f ms\n", n,
              first_ms, ms);
}

}  // namespace
}  // namespace octotrav::ros2
