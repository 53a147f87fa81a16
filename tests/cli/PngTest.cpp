#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "octree_trav/image/PngReader.h"
#include "octree_trav/image/PngWriter.h"

namespace octotrav::image {
namespace {

namespace fs = std::filesystem;

class Png : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("octotrav-png-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Png, RoundTripKeepsEveryPixel) {
  RgbaImage img(7, 5);
  for (uint32_t y = 0; y < 5; ++y) {
    for (uint32_t x = 0; x < 7; ++x) {
      img.set(x, y,
              Rgba{static_cast<uint8_t>(x * 30), static_cast<uint8_t>(y * 50),
                   static_cast<uint8_t>(x + y), static_cast<uint8_t>(255 - x)});
    }
  }
  const std::string path = (dir_ / "a.png").string();
  ASSERT_TRUE(writePng(img, path).isOk());
  Result<RgbaImage> back = readPng(path);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  ASSERT_EQ(back->width(), 7u);
  ASSERT_EQ(back->height(), 5u);
  EXPECT_EQ(back->bytes(), img.bytes());
  // Only the file itself is left: the temporary file was renamed.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(Png, ReplacesAnExistingFile) {
  const std::string path = (dir_ / "a.png").string();
  ASSERT_TRUE(writePng(RgbaImage(3, 3, Rgba{1, 2, 3, 255}), path).isOk());
  ASSERT_TRUE(writePng(RgbaImage(4, 2, Rgba{9, 8, 7, 255}), path).isOk());
  Result<RgbaImage> back = readPng(path);
  ASSERT_TRUE(back.isOk());
  EXPECT_EQ(back->width(), 4u);
  EXPECT_EQ(back->at(3, 1), (Rgba{9, 8, 7, 255}));
}

TEST_F(Png, ErrorsNameTheProblem) {
  const Status empty = writePng(RgbaImage(), (dir_ / "e.png").string());
  EXPECT_EQ(empty.code(), StatusCode::kInvalidArgument);
  const Status folder = writePng(RgbaImage(2, 2), (dir_ / "missing" / "a.png").string());
  EXPECT_EQ(folder.code(), StatusCode::kIoError);
  EXPECT_NE(folder.message().find("missing"), std::string::npos) << folder.message();
  EXPECT_EQ(readPng((dir_ / "none.png").string()).status().code(), StatusCode::kNotFound);
  std::ofstream((dir_ / "text.png").string()) << "not a png at all";
  EXPECT_EQ(readPng((dir_ / "text.png").string()).status().code(), StatusCode::kBadFile);
  // A real PNG cut short.
  const std::string good = (dir_ / "good.png").string();
  ASSERT_TRUE(writePng(RgbaImage(64, 64, Rgba{10, 200, 30, 255}), good).isOk());
  fs::resize_file(good, fs::file_size(good) / 2);
  EXPECT_EQ(readPng(good).status().code(), StatusCode::kBadFile);
}

}  // namespace
}  // namespace octotrav::image
