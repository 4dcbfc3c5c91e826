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

// The message of the InputError that `xml` gives, asserting that it names the file.
std::string named_error_of(const std::string& xml) {
  const std::string e = error_of(xml);
  EXPECT_EQ(e.rfind("f.xml: ", 0), 0u) << e;
  return e;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(VocAnnotationTest, MalformedXmlIsAnErrorWithItsLine) {
  std::string s = kTwoBottles;
  // A closing tag that does not match, on line 3.
  const std::string mismatched = std::string(s).replace(s.find("</width>"), 8, "</height>");
  const std::string e = named_error_of(mismatched);
  EXPECT_TRUE(has(e, "malformed XML at line 3")) << e;
  EXPECT_TRUE(has(e, "'<size><width>320</height>")) << e;  // the line, to find it by
  EXPECT_TRUE(has(named_error_of(""), "malformed XML")) << error_of("");
  EXPECT_TRUE(has(named_error_of("<annotation><filename>a.jpg</filename"), "malformed XML"));
  EXPECT_TRUE(has(named_error_of(std::string(s).replace(s.find("<object>"), 8, "<object")),
                  "malformed XML"));
}

TEST(VocAnnotationTest, MissingBoxFieldsAreNamed) {
  std::string s = kTwoBottles;
  const std::string no_ymin = std::string(s).replace(s.find("<ymin>87</ymin>"), 15, "");
  std::string e = named_error_of(no_ymin);
  EXPECT_TRUE(has(e, "'object[0].ymin': missing <ymin>")) << e;
  const std::size_t bb = s.find("<bndbox><xmin>1<");
  const std::string no_box =
      std::string(s).replace(bb, s.find("</bndbox>", bb) + 9 - bb, "<difficult>0</difficult>");
  e = named_error_of(no_box);
  EXPECT_TRUE(has(e, "'object[1].bndbox': missing <bndbox>")) << e;
  e = named_error_of(std::string(s).replace(s.find("<name>can</name>"), 16, ""));
  EXPECT_TRUE(has(e, "'object[1].name': missing <name>")) << e;
  e = named_error_of(std::string(s).replace(s.find("<height>240</height>"), 20, ""));
  EXPECT_TRUE(has(e, "'size.height': missing <height>")) << e;
  std::string no_size = std::string(s).replace(s.find("<size>"), 6, "<dims>");
  no_size.replace(no_size.find("</size>"), 7, "</dims>");
  e = named_error_of(no_size);
  EXPECT_TRUE(has(e, "'size': missing <size>")) << e;
}

TEST(VocAnnotationTest, NonNumericCoordinatesAreNamedWithTheirText) {
  std::string s = kTwoBottles;
  const auto with_xmin = [&](const std::string& text) {
    return std::string(s).replace(s.find("<xmin>20<"), 8, "<xmin>" + text);
  };
  EXPECT_TRUE(
      has(named_error_of(with_xmin("abc")), "'object[0].xmin': expected a number, got 'abc'"));
  EXPECT_TRUE(has(named_error_of(with_xmin("20px")), "got '20px'"));
  EXPECT_TRUE(has(named_error_of(with_xmin("")), "got ''"));
  EXPECT_TRUE(has(named_error_of(with_xmin("nan")), "got 'nan'"));
  EXPECT_TRUE(has(named_error_of(with_xmin("1e999")), "got '1e999'"));
  EXPECT_TRUE(has(named_error_of(std::string(s).replace(s.find("320"), 3, "wide")),
                  "'size.width': expected a number"));
  // Whitespace around a number is fine; so is a decimal.
  const VocAnnotation a = parse_voc_annotation(with_xmin("\n\t 19.6 "), "f.xml");
  EXPECT_EQ(a.objects[0].box.x, 20);
}

// A file that a search for "<tag>…</tag>" reads wrong and an XML parser reads right: the
// first object and the first xmin are commented out, the root, size and second object carry
// attributes, names are CDATA or hold an entity.
const char* kXmlFeatures = R"(<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE annotation>
<annotation verified="yes">
  <folder>photos</folder>
  <filename><![CDATA[b.jpg]]></filename>
  <!-- <object><name>old</name><bndbox><xmin>1</xmin><xmax>2</xmax><ymin>1</ymin><ymax>2</ymax></bndbox></object> -->
  <size units="px"><width>640</width><height>480</height></size>
  <object>
    <name><![CDATA[Plastic-bottle]]></name>
    <bndbox><!-- <xmin>999</xmin> --><xmin>20</xmin><xmax>60</xmax><ymin>30</ymin><ymax>90</ymax></bndbox>
  </object>
  <object id="2" truncated="0">
    <name>bottle &amp; cap</name>
    <part><name>cap</name><bndbox><xmin>100</xmin><xmax>110</xmax><ymin>5</ymin><ymax>15</ymax></bndbox></part>
    <bndbox><xmin>100</xmin><xmax>140</xmax><ymin>5</ymin><ymax>95</ymax></bndbox>
  </object>
</annotation>
)";

TEST(VocAnnotationTest, CommentsAttributesCdataAndEntitiesReadAsXml) {
  const VocAnnotation a = parse_voc_annotation(kXmlFeatures, "/d/b.xml");
  EXPECT_EQ(a.image_path, "/d/b.jpg");
  EXPECT_EQ(a.width, 640);
  EXPECT_EQ(a.height, 480);
  ASSERT_EQ(a.objects.size(), 2u);  // not the commented-out one
  EXPECT_EQ(a.objects[0].name, "Plastic-bottle");
  EXPECT_EQ(a.objects[0].box, cv::Rect(20, 30, 40, 60));  // not xmin 999
  EXPECT_EQ(a.objects[1].name, "bottle & cap");
  // The object's own box, not its part's (which comes first).
  EXPECT_EQ(a.objects[1].box, cv::Rect(100, 5, 40, 90));
}

TEST(VocAnnotationTest, RootThatIsNotAnAnnotationIsRefused) {
  EXPECT_TRUE(has(named_error_of("<html><annotation></annotation></html>"), "not a Pascal-VOC"));
  EXPECT_TRUE(has(named_error_of("<?xml version=\"1.0\"?><!-- nothing -->"), "Pascal-VOC"));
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

// Issue 18: a <size> beyond an int was cast (undefined behaviour) before its range check.
TEST(VocAnnotationTest, HugeOrNegativeSizesAreRefused) {
  const std::string s = kTwoBottles;
  for (const char* width : {"1e20", "-320", "0", "100001", "nan"}) {
    const std::string e = error_of(std::string(s).replace(s.find("320"), 3, width));
    EXPECT_TRUE(e.starts_with("f.xml: key 'size")) << width << ": " << e;
  }
}

TEST(VocAnnotationTest, FolderOrFifoAsAnnotationIsRefused) {
  try {
    read_voc_annotation(::testing::TempDir());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder, expected a regular Pascal-VOC annotation"),
              std::string::npos)
        << e.what();
  }
}

// Found by the fuzz smoke run: a box starting within a pixel beyond the right edge lay
// outside the image, and a value with a newline broke the one-line message.
TEST(VocAnnotationTest, BoxesAtTheEdgeStayInsideAndMessagesStayOneLine) {
  const std::string s = kTwoBottles;
  std::string edge = s;
  edge.replace(edge.find("<xmin>20</xmin><xmax>295</xmax>"), 31,
               "<xmin>320.7</xmin><xmax>320.9</xmax>");
  const VocAnnotation a = parse_voc_annotation(edge, "f.xml");
  EXPECT_EQ(a.objects[0].box, cv::Rect(319, 87, 1, 70));
  const std::string e = error_of(std::string(s).replace(s.find("295"), 3, "29\n5"));
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_NE(e.find("got '29?5'"), std::string::npos) << e;
}

}  // namespace
}  // namespace osr::io
