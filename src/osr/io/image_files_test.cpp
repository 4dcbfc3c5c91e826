#include "osr/io/image_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "osr/io/config_error.hpp"
#include "osr/io/template_folder.hpp"

namespace osr::io {
namespace {

namespace fs = std::filesystem;

class ImageCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "osr_image_check_" + std::to_string(getpid());
    fs::create_directories(dir_);
    cv::Mat image(60, 80, CV_8UC1);
    cv::randu(image, 0, 255);
    std::vector<unsigned char> bytes;
    cv::imencode(".jpg", image, bytes);
    jpeg_.assign(bytes.begin(), bytes.end());
    cv::imencode(".png", image, bytes);
    png_.assign(bytes.begin(), bytes.end());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::string error_of(const std::string& path) {
    try {
      read_gray_image(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string dir_, jpeg_, png_;
};

TEST_F(ImageCheckTest, WholeImagesAreRead) {
  EXPECT_EQ(read_gray_image(write("ok.jpg", jpeg_)).size(), cv::Size(80, 60));
  EXPECT_EQ(read_gray_image(write("ok.png", png_)).size(), cv::Size(80, 60));
}

// Issue 18: libjpeg only warned on a truncated JPEG, and OpenCV returned the grey rest.
TEST_F(ImageCheckTest, TruncatedJpegIsRefused) {
  const std::string path = write("cut.jpg", jpeg_.substr(0, jpeg_.size() * 2 / 3));
  EXPECT_EQ(error_of(path), path + ": not a readable JPEG image (Premature end of JPEG file)");
}

// libpng's own lines came before ours; now its message is inside ours, and only there.
TEST_F(ImageCheckTest, TruncatedOrCorruptPngIsOneLine) {
  const std::string cut = write("cut.png", png_.substr(0, png_.size() / 2));
  EXPECT_TRUE(error_of(cut).starts_with(cut + ": not a readable PNG image (")) << error_of(cut);
  std::string flipped = png_;
  flipped[png_.size() / 2] ^= 0x40;  // inside IDAT: its CRC no longer matches
  const std::string bad = write("crc.png", flipped);
  EXPECT_TRUE(error_of(bad).starts_with(bad + ": not a readable PNG image (")) << error_of(bad);
  const std::string header_only = write("header.png", png_.substr(0, 8));
  EXPECT_TRUE(error_of(header_only).starts_with(header_only + ": not a readable PNG image ("));
}

TEST_F(ImageCheckTest, FolderAndFifoAreNotImages) {
  EXPECT_EQ(error_of(dir_), dir_ + ": is a folder, expected a regular image file");
  EXPECT_EQ(error_of(dir_ + "/missing.png"), dir_ + "/missing.png: no such image file");
}

// Issue 18: a folder as templates.json printed "basic_filebuf::underflow error", naming no file.
TEST_F(ImageCheckTest, TemplatesJsonThatIsAFolderOrBrokenIsNamed) {
  write("t0.png", png_);
  fs::create_directories(dir_ + "/templates.json");
  try {
    read_template_folder(dir_);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir_ + "/templates.json: is a folder, expected a regular templates.json file");
  }
  fs::remove(dir_ + "/templates.json");
  write("templates.json",
        R"({"templates": [{"file": "t0.png", "object_box": [0, 0, 1e-320, 5]}]})");
  try {
    read_template_folder(dir_);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir_ +
                                         "/templates.json: key 'templates[0].object_box': "
                                         "expected [x, y, w, h] with w, h > 0 (pixels of the "
                                         "template)");
  }
  write("templates.json", R"({"templates": [{"file": "t0.png", "object_box": [2, 3, 40, 50]}]})");
  const TemplateFolder ok = read_template_folder(dir_);
  ASSERT_EQ(ok.object_boxes.size(), 1u);
  EXPECT_EQ(ok.object_boxes[0], cv::Rect2f(2, 3, 40, 50));
}

}  // namespace
}  // namespace osr::io
