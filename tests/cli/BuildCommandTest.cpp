#include <gtest/gtest.h>
#include <octomap/ScanGraph.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>

#include "CliTestSupport.h"

namespace octotrav::cli_test {
namespace {

std::size_t number(const std::string& text, const std::string& key) {
  const std::string v = keyValue(text, key);
  EXPECT_FALSE(v.empty()) << "no '" << key << "' in:\n" << text;
  return v.empty() ? 0 : std::stoul(v);
}

// A scan sequence folder with the scene twice (a second pose 0.2 m further along x).
void writeSequence(const TempDir& dir, const std::string& row2_override = "") {
  writePcd(dir.file("a.pcd"), floorAndWallScene(), PcdData::kBinary, true);
  writePcd(dir.file("b.pcd"), floorAndWallScene(), PcdData::kAscii, false);
  std::string csv = "file,stamp,x,y,z,qw,qx,qy,qz\na.pcd,0.0,0,0,1,1,0,0,0\n";
  csv += row2_override.empty() ? "b.pcd,0.1,0.2,0,1,1,0,0,0\n" : row2_override + "\n";
  writeText(dir.file("poses.csv"), csv);
}

TEST(BuildCommand, LoosePcdWithPoseWritesMapAndSummaryOnStderr) {
  TempDir dir;
  writePcd(dir.file("scene.pcd"), floorAndWallScene(), PcdData::kAscii, false);
  const RunResult r = runOctotrav({"build", "--resolution", "0.1", "--pose", kScenePose, "--out",
                                   dir.file("m.ot"), dir.file("scene.pcd")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "") << "build's result is the map file; stdout stays empty";
  EXPECT_TRUE(fileExists(dir.file("m.ot")));
  EXPECT_EQ(number(r.err, "scans"), 1u);
  EXPECT_EQ(number(r.err, "points_read"), floorAndWallScene().size());
  EXPECT_EQ(number(r.err, "points_inserted"), floorAndWallScene().size());
  EXPECT_GT(number(r.err, "surface_voxels"), 100u);
  EXPECT_GT(number(r.err, "voxels"), 0u);
  EXPECT_FALSE(keyValue(r.err, "points_per_second").empty());
  const double share = std::stod(keyValue(r.err, "traversable_share"));
  EXPECT_GT(share, 0.3);
  EXPECT_LT(share, 1.0);
  // Not a terminal: no progress line (carriage returns) in the captured stderr.
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
}

TEST(BuildCommand, ScanSequenceFolderBinaryAndAsciiPcd) {
  TempDir dir;
  writeSequence(dir);
  const RunResult r =
      runOctotrav({"build", "--resolution", "0.1", "--out", dir.file("m.ot"), dir.path()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(number(r.err, "scans"), 2u);
  EXPECT_EQ(number(r.err, "scans_skipped"), 0u);
}

TEST(BuildCommand, CompressedPcdGivesTheSameMapAsBinary) {
  TempDir dir;
  writePcd(dir.file("c.pcd"), floorAndWallScene(), PcdData::kBinaryCompressed, true);
  writePcd(dir.file("b.pcd"), floorAndWallScene(), PcdData::kBinary, true);
  const RunResult c = runOctotrav({"build", "--resolution", "0.1", "--pose", kScenePose, "--out",
                                   dir.file("c.ot"), dir.file("c.pcd")});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(number(c.err, "points_inserted"), floorAndWallScene().size());
  const RunResult b = runOctotrav({"build", "--resolution", "0.1", "--pose", kScenePose, "--out",
                                   dir.file("b.ot"), dir.file("b.pcd")});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(readText(dir.file("c.ot")), readText(dir.file("b.ot")));
  // Cut short, the compressed file is refused like any other.
  const std::string full = readText(dir.file("c.pcd"));
  writeText(dir.file("cut.pcd"), full.substr(0, full.size() - 1000));
  const RunResult cut =
      runOctotrav({"build", "--pose", kScenePose, "--out", dir.file("x.ot"), dir.file("cut.pcd")});
  EXPECT_EQ(cut.exit_code, 2) << cut.err;
  EXPECT_NE(cut.err.find("cut.pcd"), std::string::npos) << cut.err;
}

// KITTI's Velodyne format: float32 x, y, z, remission, little endian, no header.
std::string kittiBytes(const std::vector<Point>& points) {
  std::string bytes;
  for (const Point& p : points) {
    const float rec[4] = {p[0], p[1], p[2], 0.25f};
    for (float f : rec) {
      uint32_t u = 0;
      std::memcpy(&u, &f, 4);
      for (int b = 0; b < 4; ++b) bytes.push_back(static_cast<char>((u >> (8 * b)) & 0xFF));
    }
  }
  return bytes;
}

TEST(BuildCommand, KittiBinGivesTheSameMapAsPcd) {
  TempDir dir;
  writeText(dir.file("000000.bin"), kittiBytes(floorAndWallScene()));
  writePcd(dir.file("scene.pcd"), floorAndWallScene(), PcdData::kBinary, true);
  const RunResult k = runOctotrav({"build", "--resolution", "0.1", "--pose", kScenePose, "--out",
                                   dir.file("k.ot"), dir.file("000000.bin")});
  ASSERT_EQ(k.exit_code, 0) << k.err;
  EXPECT_EQ(number(k.err, "points_read"), floorAndWallScene().size());
  const RunResult p = runOctotrav({"build", "--resolution", "0.1", "--pose", kScenePose, "--out",
                                   dir.file("p.ot"), dir.file("scene.pcd")});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(readText(dir.file("k.ot")), readText(dir.file("p.ot")));

  // In a scan sequence folder, named by poses.csv beside a PCD file.
  writeText(dir.file("poses.csv"),
            "file,stamp,x,y,z,qw,qx,qy,qz\n000000.bin,0.0,0,0,1,1,0,0,0\n"
            "scene.pcd,0.1,0,0,1,1,0,0,0\n");
  const RunResult seq =
      runOctotrav({"build", "--resolution", "0.1", "--out", dir.file("s.ot"), dir.path()});
  ASSERT_EQ(seq.exit_code, 0) << seq.err;
  EXPECT_EQ(number(seq.err, "scans"), 2u);
  EXPECT_EQ(number(seq.err, "points_read"), 2 * floorAndWallScene().size());

  // A size that is not a whole number of 16-byte points is refused, naming the file.
  writeText(dir.file("cut.bin"), kittiBytes(floorAndWallScene()).substr(0, 16 * 100 + 7));
  const RunResult cut =
      runOctotrav({"build", "--pose", kScenePose, "--out", dir.file("x.ot"), dir.file("cut.bin")});
  EXPECT_EQ(cut.exit_code, 2) << cut.err;
  EXPECT_NE(cut.err.find("cut.bin"), std::string::npos) << cut.err;
  EXPECT_NE(cut.err.find("16"), std::string::npos) << cut.err;
  EXPECT_FALSE(fileExists(dir.file("x.ot")));
}

TEST(BuildCommand, BundledSequenceCountsNoReturnPoints) {
  TempDir dir;
  const RunResult r = runOctotrav({"build", "--resolution", "0.2", "--max-range", "12",
                                   "--baseline-octomap", "--out", dir.file("m.ot"),
                                   std::string(OCTOTRAV_BUNDLED_DATA) + "/fast-gicp-hdl32"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(number(r.err, "scans"), 2u);
  // Numbers from the data's README: 69,088 + 69,792 points, 5,032 + 5,107 without return.
  EXPECT_EQ(number(r.err, "points_read"), 138880u);
  EXPECT_EQ(number(r.err, "points_dropped_no_return"), 10139u);
  EXPECT_EQ(number(r.err, "points_inserted"), 138880u - 10139u);
  // The baseline is timed on exactly the points our map inserted.
  EXPECT_EQ(number(r.err, "baseline_octomap_points"), number(r.err, "points_inserted"));
  EXPECT_FALSE(keyValue(r.err, "baseline_octomap_points_per_second").empty());
}

TEST(BuildCommand, VoxelGridDownsamplingMergesPoints) {
  TempDir dir;
  writePcd(dir.file("scene.pcd"), floorAndWallScene(), PcdData::kBinary, false);
  const RunResult r = runOctotrav({"build", "--resolution", "0.1", "--voxel", "0.3", "--pose",
                                   kScenePose, "--out", dir.file("m.ot"), dir.file("scene.pcd")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(number(r.err, "points_merged_by_voxel_grid"), 1000u);
  EXPECT_EQ(number(r.err, "points_inserted") + number(r.err, "points_merged_by_voxel_grid"),
            floorAndWallScene().size());
}

TEST(BuildCommand, ScanGraphInput) {
  TempDir dir;
  octomap::ScanGraph graph;
  auto* scan = new octomap::Pointcloud();
  for (const Point& p : floorAndWallScene()) scan->push_back(p[0], p[1], p[2]);
  graph.addNode(scan, octomap::pose6d(0, 0, 1, 0, 0, 0));  // the graph owns the scan
  ASSERT_TRUE(graph.writeBinary(dir.file("scene.graph")));
  const RunResult r = runOctotrav(
      {"build", "--resolution", "0.1", "--out", dir.file("m.ot"), dir.file("scene.graph")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(number(r.err, "scans"), 1u);
  // The node pose put the sensor 1 m up: the floor lands at z = 0 and answers there.
  const RunResult q = runOctotrav({"query", dir.file("m.ot"), "0", "0", "0"});
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(q.out.substr(0, 18), "0.050 0.050 0.050 ") << q.out;
}

TEST(BuildCommand, GarbageScanGraphIsRefused) {
  TempDir dir;
  std::mt19937 rng(7);
  std::string junk(2048, '\0');
  for (char& c : junk) c = static_cast<char>(rng() & 0xFF);
  writeText(dir.file("junk.graph"), junk);
  writeText(dir.file("empty.graph"), "");
  for (const char* name : {"junk.graph", "empty.graph"}) {
    const RunResult r = runOctotrav({"build", "--out", dir.file("m.ot"), dir.file(name)});
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
  }
}

TEST(BuildCommand, PlyInput) {
  TempDir dir;
  buildSceneMap(dir, dir.file("m.ot"));
  ASSERT_EQ(runOctotrav({"export", dir.file("m.ot"), "--ply", dir.file("s.ply")}).exit_code, 0);
  const RunResult r = runOctotrav({"build", "--resolution", "0.1", "--pose", "0,0,2,1,0,0,0",
                                   "--out", dir.file("p.ot"), dir.file("s.ply")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(number(r.err, "points_read"), 100u);
}

TEST(BuildCommand, BadQuaternionRowNamesFileAndLine) {
  TempDir dir;
  writeSequence(dir, "b.pcd,0.1,0,0,1,2,0,0,0");
  const RunResult r = runOctotrav({"build", "--out", dir.file("m.ot"), dir.path()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("poses.csv:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("quaternion"), std::string::npos) << r.err;
  EXPECT_FALSE(fileExists(dir.file("m.ot")));
  EXPECT_EQ(r.out, "");
}

TEST(BuildCommand, UnparsableRowNamesFileAndLine) {
  TempDir dir;
  writeSequence(dir, "b.pcd,0.1,zero,0,1,1,0,0,0");
  const RunResult r = runOctotrav({"build", "--out", dir.file("m.ot"), dir.path()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("poses.csv:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'zero'"), std::string::npos) << r.err;
}

TEST(BuildCommand, WrongPosesHeaderIsRefused) {
  TempDir dir;
  writeSequence(dir);
  writeText(dir.file("poses.csv"), "file,x,y,z\na.pcd,0,0,1\n");
  const RunResult r = runOctotrav({"build", "--skip-bad", "--out", dir.file("m.ot"), dir.path()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("poses.csv:1"), std::string::npos) << r.err;
}

TEST(BuildCommand, TruncatedPcdIsRefusedWithoutCrash) {
  TempDir dir;
  writePcd(dir.file("full.pcd"), floorAndWallScene(), PcdData::kBinary, true);
  const std::string full = readText(dir.file("full.pcd"));
  writeText(dir.file("cut.pcd"), full.substr(0, full.size() / 2));
  const RunResult r =
      runOctotrav({"build", "--pose", kScenePose, "--out", dir.file("m.ot"), dir.file("cut.pcd")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cut.pcd"), std::string::npos) << r.err;
}

TEST(BuildCommand, TruncatedAsciiAndGarbagePcdAreRefused) {
  TempDir dir;
  writePcd(dir.file("full.pcd"), floorAndWallScene(), PcdData::kAscii, false);
  const std::string full = readText(dir.file("full.pcd"));
  writeText(dir.file("cut.pcd"), full.substr(0, 300));
  std::mt19937 rng(42);
  std::string junk(4096, '\0');
  for (char& c : junk) c = static_cast<char>(rng() & 0xFF);
  writeText(dir.file("junk.pcd"), junk);
  writeText(dir.file("lying.pcd"),
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4000000000\n"
            "HEIGHT 1\nPOINTS 4000000000\nDATA binary\n");
  for (const char* name : {"cut.pcd", "junk.pcd", "lying.pcd"}) {
    const RunResult r =
        runOctotrav({"build", "--pose", kScenePose, "--out", dir.file("m.ot"), dir.file(name)});
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
  }
}

TEST(BuildCommand, SkipBadGoesOnAndCountsSkippedScans) {
  TempDir dir;
  writeSequence(dir, "b.pcd,0.1,0,0,1,0,0,0,0");
  writeText(dir.file("poses.csv"),
            readText(dir.file("poses.csv")) + "missing.pcd,0.2,0,0,1,1,0,0,0\n");
  const RunResult without = runOctotrav({"build", "--out", dir.file("m.ot"), dir.path()});
  EXPECT_EQ(without.exit_code, 2);
  EXPECT_NE(without.err.find("--skip-bad"), std::string::npos) << without.err;
  const RunResult r = runOctotrav({"build", "--skip-bad", "--out", dir.file("m.ot"), dir.path()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(number(r.err, "scans"), 1u);
  EXPECT_EQ(number(r.err, "scans_skipped"), 2u);
  EXPECT_NE(r.err.find("missing.pcd"), std::string::npos) << r.err;
  EXPECT_TRUE(fileExists(dir.file("m.ot")));
}

TEST(BuildCommand, UsageErrors) {
  TempDir dir;
  writePcd(dir.file("s.pcd"), floorAndWallScene(), PcdData::kBinary, false);
  const std::vector<std::vector<std::string>> bad = {
      {"build", dir.file("s.pcd"), "--pose", kScenePose},                          // no --out
      {"build", "--out", dir.file("m.ot"), dir.file("s.pcd")},                     // no --pose
      {"build", "--out", dir.file("m.ot"), "--pose", "0,0,1", dir.file("s.pcd")},  // short pose
      {"build", "--out", dir.file("m.ot"), "--resolution", "-1", "--pose", kScenePose,
       dir.file("s.pcd")},
      {"build", "--out", dir.file("m.ot"), dir.file("nothing-here.pcd")},
      {"build", "--out", dir.file("m.ot"), "--frobnicate", dir.file("s.pcd")},
      {"build", "--out", dir.file("m.ot"), dir.file("s.txt")},
  };
  writeText(dir.file("s.txt"), "x");
  for (const auto& args : bad) {
    const RunResult r = runOctotrav(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
    EXPECT_EQ(r.out, "");
  }
  EXPECT_FALSE(fileExists(dir.file("m.ot")));
}

}  // namespace
}  // namespace octotrav::cli_test
