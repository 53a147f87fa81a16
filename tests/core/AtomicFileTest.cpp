// util::writeFileAtomically: a reader sees the old file or the whole new one, and a failure
// leaves neither a temporary file nor a changed old one.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "octree_trav/util/AtomicFile.h"

namespace octotrav::util {
namespace {

namespace fs = std::filesystem;

/// A fresh directory of its own for each test, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("octotrav_atomic_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path)) out.push_back(e.path().filename().string());
    return out;
  }
};

std::string contents(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void put(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(AtomicFile, WritesTheWholeNewContentAndLeavesOnlyTheFile) {
  TempDir dir;
  const std::string path = dir.file("out.bin");
  put(path, "old content");
  // Larger than any stream buffer, with every byte value.
  std::string bytes;
  for (int i = 0; i < 3 * 1024 * 1024 + 7; ++i) bytes.push_back(static_cast<char>(i * 131 % 256));
  ASSERT_TRUE(writeFileAtomically(path, "test", bytes).isOk());
  EXPECT_EQ(contents(path), bytes);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.bin"});
  // A writer given the temporary path: it lies in the same directory, beside the file.
  std::string seen;
  ASSERT_TRUE(writeFileAtomically(path, "test", [&](const std::string& temp) {
                seen = temp;
                put(temp, "second");
                return Status::ok();
              }).isOk());
  EXPECT_EQ(fs::path(seen).parent_path(), dir.path);
  EXPECT_EQ(contents(path), "second");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.bin"});
}

TEST(AtomicFile, AWriterThatFailsHalfWayLeavesTheOldFileAndNoTemporary) {
  TempDir dir;
  const std::string path = dir.file("out.csv");
  put(path, "old content");
  const Status st = writeFileAtomically(path, "test", [](const std::string& temp) {
    std::ofstream f(temp, std::ios::binary);
    f << "half of the new";
    f.close();
    return Status::io("the stream broke");
  });
  ASSERT_FALSE(st.isOk());
  EXPECT_NE(st.message().find("the stream broke"), std::string::npos) << st.message();
  EXPECT_EQ(contents(path), "old content");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.csv"});
}

TEST(AtomicFile, AStreamErrorIsAFailureNotAShortFile) {
  TempDir dir;
  const std::string path = dir.file("out.txt");
  put(path, "old content");
  // The writer's stream fails when it writes to what is not a file: the temporary is replaced
  // by a directory, which the stream cannot open.
  const Status st = writeFileAtomically(path, "test", [](const std::string& temp) {
    fs::remove(temp);
    fs::create_directory(temp);
    std::ofstream f(temp, std::ios::binary);
    f << "new";
    f.close();
    return f ? Status::ok() : Status::io("stream error on '" + temp + "'");
  });
  ASSERT_FALSE(st.isOk());
  EXPECT_EQ(contents(path), "old content");
  // The failed temporary (here a directory) is removed too.
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, ARenameThatFailsLeavesTheTargetAndNoTemporary) {
  TempDir dir;
  // The target is a directory that is not empty: rename(2) refuses to replace it.
  const std::string path = dir.file("taken");
  fs::create_directory(path);
  put(dir.file("taken/inside"), "kept");
  const Status st = writeFileAtomically(path, "test", std::string("new"));
  ASSERT_FALSE(st.isOk());
  EXPECT_NE(st.message().find("rename"), std::string::npos) << st.message();
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_EQ(contents(dir.file("taken/inside")), "kept");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken"});
}

TEST(AtomicFile, ADirectoryThatCannotBeWrittenIsRefusedAndTheOldFileKept) {
  TempDir dir;
  EXPECT_FALSE(writeFileAtomically(dir.file("missing/out.bin"), "test", std::string("x")).isOk());
  EXPECT_TRUE(dir.entries().empty());
  EXPECT_FALSE(writeFileAtomically("", "test", std::string("x")).isOk());
  const std::string path = dir.file("out.bin");
  put(path, "old content");
  ASSERT_EQ(::chmod(dir.path.c_str(), 0500), 0);
  if (::access(dir.path.c_str(), W_OK) == 0) {
    GTEST_SKIP() << "this user writes into read-only directories (root)";
  }
  const Status st = writeFileAtomically(path, "test", std::string("new"));
  EXPECT_FALSE(st.isOk());
  EXPECT_NE(st.message().find("temporary"), std::string::npos) << st.message();
  EXPECT_EQ(contents(path), "old content");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.bin"});
}

TEST(AtomicFile, TheNewFileHasTheUsualModeNotAPrivateOne) {
  TempDir dir;
  const std::string path = dir.file("out.bin");
  const mode_t old_mask = ::umask(022);
  const Status st = writeFileAtomically(path, "test", std::string("x"));
  ::umask(old_mask);
  ASSERT_TRUE(st.isOk());
  struct stat info {};
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0644u);
}

}  // namespace
}  // namespace octotrav::util
