#pragma once

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

namespace octotrav::cli_test {

/// What one run of the octotrav program did.
struct RunResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs the built octotrav program with `args` and waits for it.
RunResult runOctotrav(const std::vector<std::string>& args);
/// Runs any program (absolute path) the same way.
RunResult runProgram(const std::string& program, const std::vector<std::string>& args);

/// A fresh folder under the system's temporary directory, removed with everything in it.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

using Point = std::array<float, 3>;

enum class PcdData { kAscii, kBinary, kBinaryCompressed };

/// Writes a PCD v0.7 file with fields x y z (and intensity = 0.5 when asked). binary_compressed
/// is written as PCL lays it out (fields one after another, LZF) with LZF literal runs only.
void writePcd(const std::string& path, const std::vector<Point>& points, PcdData data,
              bool with_intensity);

/// A 6 x 6 m floor at z = 0 with a 1.2 m wall along x = 2, as seen from a sensor at (0, 0, 1)
/// with identity orientation: points in the sensor frame.
std::vector<Point> floorAndWallScene();
/// The pose argument that puts the scene's sensor where it belongs.
constexpr const char* kScenePose = "0,0,1,1,0,0,0";

/// Builds the scene at 0.1 m into `map_path`; fails the calling test when the build fails.
void buildSceneMap(const TempDir& dir, const std::string& map_path);

/// A test with the scene built at 0.1 m into map_ in a fresh folder.
class SceneMapTest : public ::testing::Test {
 protected:
  void SetUp() override { buildSceneMap(dir_, map_); }
  TempDir dir_;
  std::string map_ = dir_.file("scene.ot");
};

void writeText(const std::string& path, const std::string& text);
std::string readText(const std::string& path);
bool fileExists(const std::string& path);
/// Splits at '\n', dropping the empty piece after a final newline.
std::vector<std::string> lines(const std::string& text);
/// The value of a "key: value" line in text, empty when there is none.
std::string keyValue(const std::string& text, const std::string& key);

}  // namespace octotrav::cli_test
