#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "osr/io/config_error.hpp"
#include "osr/io/frame_reader.hpp"

namespace osr::io {
namespace {

namespace fs = std::filesystem;

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("osr_otb_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

TEST(OtbGroundtruthTest, ReadsCommaAndWhitespaceSeparatedBoxesWithCrlfOrLf) {
  const auto boxes = read_otb_groundtruth(
      write_temp("mixed.txt", "10,20,30,40\r\n11\t21\t31\t41\n12 22 32 42\r\n\r\n"));
  ASSERT_EQ(boxes.size(), 3u);
  EXPECT_EQ(boxes[0], cv::Rect2d(10, 20, 30, 40));
  EXPECT_EQ(boxes[1], cv::Rect2d(11, 21, 31, 41));
  EXPECT_EQ(boxes[2], cv::Rect2d(12, 22, 32, 42));
}

TEST(OtbGroundtruthTest, BadLinesNameTheLine) {
  const std::string bad = write_temp("bad.txt", "1,2,3,4\n1,2,x,4\n");
  try {
    read_otb_groundtruth(bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_otb_groundtruth(write_temp("three.txt", "1,2,3\n")), InputError);
  EXPECT_THROW(read_otb_groundtruth(write_temp("zero.txt", "1,2,0,4\n")), InputError);
  EXPECT_THROW(read_otb_groundtruth(write_temp("empty.txt", "\n\n")), InputError);
  EXPECT_THROW(read_otb_groundtruth("/nonexistent/groundtruth_rect.txt"), InputError);
}

TEST(FrameReaderTest, MissingOrEmptyInputIsAnInputError) {
  EXPECT_THROW(FrameReader("/nonexistent/video.avi"), InputError);
  const fs::path empty = fs::temp_directory_path() / "osr_otb_empty_dir";
  fs::create_directories(empty);
  EXPECT_THROW(FrameReader(empty.string()), InputError);
  EXPECT_THROW(FrameReader(write_temp("not_a_video.avi", "garbage")), InputError);
}

TEST(FrameReaderTest, ReadsAnOtbFolderInNameOrderInColour) {
  const fs::path dir = fs::temp_directory_path() / "osr_otb_seq";
  fs::create_directories(dir / "img");
  for (int i = 1; i <= 3; ++i) {
    const cv::Mat frame(24, 32, CV_8UC3, cv::Scalar(10.0 * i, 0, 0));
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", i);
    ASSERT_TRUE(cv::imwrite((dir / "img" / name).string(), frame));
  }
  std::ofstream(dir / "groundtruth_rect.txt") << "1,2,3,4\n";
  ASSERT_TRUE(otb_groundtruth_path(dir.string()));
  FrameReader reader(dir.string());
  EXPECT_TRUE(reader.is_folder());
  EXPECT_EQ(reader.frame_size(), cv::Size(32, 24));
  cv::Mat bgr;
  for (int i = 1; i <= 3; ++i) {
    ASSERT_TRUE(reader.next(bgr));
    EXPECT_EQ(bgr.type(), CV_8UC3);
    EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0)[0], 10 * i);
  }
  EXPECT_FALSE(reader.next(bgr));
}

}  // namespace
}  // namespace osr::io
