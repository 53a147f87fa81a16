#include "CliTestSupport.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace octotrav::cli_test {

namespace fs = std::filesystem;

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "octotrav-cli-test-XXXXXX").string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!::mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
  path_ = buf.data();
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

RunResult runOctotrav(const std::vector<std::string>& args) {
  return runProgram(OCTOTRAV_CLI_BINARY, args);
}

RunResult runProgram(const std::string& program, const std::vector<std::string>& args) {
  TempDir io;
  const std::string out = io.file("stdout"), err = io.file("stderr");
  std::vector<std::string> argv_s = {program};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  RunResult r;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    ADD_FAILURE() << "cannot start " << argv[0];
    return r;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) {
    ADD_FAILURE() << "waitpid failed";
    return r;
  }
  // A crash (signal) shows as 128 + signal, which no test expects.
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = readText(out);
  r.err = readText(err);
  return r;
}

namespace {

// LZF data made of literal runs only (a control byte below 32 is a run of ctrl + 1 bytes): valid
// LZF that any LZF decoder, PCL's included, expands to `raw`.
std::string lzfLiterals(const std::string& raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); i += 32) {
    const std::size_t n = std::min<std::size_t>(32, raw.size() - i);
    out.push_back(static_cast<char>(n - 1));
    out.append(raw, i, n);
  }
  return out;
}

}  // namespace

void writePcd(const std::string& path, const std::vector<Point>& points, PcdData data,
              bool with_intensity) {
  std::ofstream f(path, std::ios::binary);
  f << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n";
  f << (with_intensity ? "FIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
                       : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n");
  const char* name = data == PcdData::kAscii    ? "ascii"
                     : data == PcdData::kBinary ? "binary"
                                                : "binary_compressed";
  f << "WIDTH " << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points.size()
    << "\nDATA " << name << "\n";
  const float intensity = 0.5f;
  if (data == PcdData::kBinaryCompressed) {
    std::string raw;
    for (int field = 0; field < (with_intensity ? 4 : 3); ++field) {
      for (const Point& p : points) {
        const float v = field < 3 ? p[static_cast<std::size_t>(field)] : intensity;
        raw.append(reinterpret_cast<const char*>(&v), sizeof v);
      }
    }
    const std::string packed = lzfLiterals(raw);
    const auto packed_size = static_cast<uint32_t>(packed.size());
    const auto raw_size = static_cast<uint32_t>(raw.size());
    f.write(reinterpret_cast<const char*>(&packed_size), sizeof packed_size);
    f.write(reinterpret_cast<const char*>(&raw_size), sizeof raw_size);
    f << packed;
    return;
  }
  for (const Point& p : points) {
    if (data == PcdData::kAscii) {
      f << p[0] << " " << p[1] << " " << p[2] << (with_intensity ? " 0.5\n" : "\n");
    } else {
      f.write(reinterpret_cast<const char*>(p.data()), sizeof(float) * 3);
      if (with_intensity) f.write(reinterpret_cast<const char*>(&intensity), sizeof intensity);
    }
  }
}

std::vector<Point> floorAndWallScene() {
  // 2.5 cm spacing: about 16 endpoints per 0.1 m voxel, so the floor is measured well enough for
  // its variance to fall under the robot's threshold.
  std::vector<Point> pts;
  const int n = 240;
  const float step = 6.f / n;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) pts.push_back({-3.f + step * i, -3.f + step * j, -1.f});
  }
  for (int j = 0; j <= n; ++j) {
    for (int k = 0; k <= 48; ++k) pts.push_back({2.f, -3.f + step * j, -1.f + step * k});
  }
  return pts;
}

void buildSceneMap(const TempDir& dir, const std::string& map_path) {
  const std::string pcd = dir.file("scene.pcd");
  writePcd(pcd, floorAndWallScene(), PcdData::kBinary, false);
  const RunResult r =
      runOctotrav({"build", "--resolution", "0.1", "--pose", kScenePose, "--out", map_path, pcd});
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

std::string readText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

bool fileExists(const std::string& path) { return fs::exists(path); }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == '\n') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::string keyValue(const std::string& text, const std::string& key) {
  for (const std::string& l : lines(text)) {
    if (l.rfind(key + ": ", 0) == 0) return l.substr(key.size() + 2);
  }
  return "";
}

}  // namespace octotrav::cli_test
