#include "osr/io/voc_annotation.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"

namespace osr::io {
namespace {

const char* kTwoBottles = R"(<annotation>
	<filename>a.jpg</filename>
	<size><width>320</width><height>240</height><depth>3</depth></size>
	<object><name>Plastic-bottle</name>
		<bndbox><xmin>20</xmin><xmax>295</xmax><ymin>87</ymin><ymax>157.0</ymax></bndbox>
	</object>
	<object><name>can</name>
		<bndbox><xmin>1</xmin><xmax>11</xmax><ymin>2</ymin><ymax>40</ymax></bndbox>
	</object>
</annotation>)";

TEST(VocAnnotationTest, ParsesSizeAndBoxes) {
  const VocAnnotation a = parse_voc_annotation(kTwoBottles, "/data/x/a.xml");
  EXPECT_EQ(a.image_path, "/data/x/a.jpg");
  EXPECT_EQ(a.width, 320);
  EXPECT_EQ(a.height, 240);
  ASSERT_EQ(a.objects.size(), 2u);
  EXPECT_EQ(a.objects[0].name, "Plastic-bottle");
  EXPECT_EQ(a.objects[0].box, cv::Rect(20, 87, 275, 70));
  EXPECT_EQ(a.objects[1].name, "can");
  EXPECT_EQ(a.objects[1].box, cv::Rect(1, 2, 10, 38));
}

std::string error_of(const std::string& xml) {
  try {
    parse_voc_annotation(xml, "f.xml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(VocAnnotationTest, MalformedFilesNameWhatIsWrong) {
  std::string s = kTwoBottles;
  EXPECT_NE(error_of("<html></html>").find("not a Pascal-VOC"), std::string::npos);
  EXPECT_NE(error_of(std::string(s).replace(s.find("295"), 3, "2x5")).find("object[0].xmax"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(s).replace(s.find("<xmax>11"), 8, "<xmax>0")).find("xmin < xmax"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(s).replace(s.find("</annotation>"), 13, "")).find("Pascal-VOC"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(s).replace(s.find("<size>"), 6, "<sise>")).find("size"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(s).replace(s.find("a.jpg"), 5, "../a.jpg")).find("filename"),
            std::string::npos);
}

TEST(VocAnnotationTest, ReadsTheSharedBottlePhotos) {
  const std::string dir = std::string(OSR_SHARED_DIR) + "/data/bottles/images";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no shared data at " << dir;
  const auto all = read_voc_folder(dir);
  EXPECT_EQ(all.size(), 105u);
  size_t objects = 0;
  for (const auto& a : all) {
    objects += a.objects.size();
    EXPECT_TRUE(std::filesystem::exists(a.image_path)) << a.image_path;
  }
  EXPECT_EQ(objects, 135u);  // counted with grep -c "<object>"
  const cv::Mat first = read_gray_image(all.front().image_path);
  EXPECT_EQ(first.cols, all.front().width);
  EXPECT_EQ(first.rows, all.front().height);
}

TEST(ImageFilesTest, EmptyFolderMissingFileAndNonImageAreClearErrors) {
  const std::string dir = ::testing::TempDir() + "osr_image_files_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  EXPECT_THROW(list_image_files(dir), InputError);
  EXPECT_THROW(list_image_files(dir + "/nope"), InputError);
  EXPECT_THROW(read_voc_folder(dir), InputError);
  std::ofstream(dir + "/notes.png") << "this is not a PNG";
  std::ofstream(dir + "/readme.txt") << "ignored";
  EXPECT_EQ(list_image_files(dir).size(), 1u);
  try {
    read_gray_image(dir + "/notes.png");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not an image"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_gray_image(dir + "/missing.png"), InputError);
  const cv::Mat img(5, 7, CV_8UC1, cv::Scalar(9));
  write_image(img, dir + "/ok.png");
  EXPECT_EQ(read_gray_image(dir + "/ok.png").cols, 7);
  EXPECT_TRUE(has_image_extension("X.JPEG"));
  EXPECT_FALSE(has_image_extension("x.xml"));
}

}  // namespace
}  // namespace osr::io
