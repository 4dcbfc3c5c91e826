#include "osr/io/head_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "osr/io/config_error.hpp"
#include "osr/io/config_test_util.hpp"

namespace osr::io {
namespace {

const std::string kShipped = std::string(OSR_SOURCE_DIR) + "/config/sensor_head.yaml";

using testing::replace_first;

// The error message parse_head_config gives for the default text with one edit applied.
std::string error_after(const std::string& from, const std::string& to) {
  return testing::error_after_edit(default_head_config_yaml(), from, to,
                                   [](const std::string& t) { parse_head_config(t, "head.yaml"); });
}

TEST(HeadConfigTest, ShippedFileLoadsAndMatchesTheInCodeDesign) {
  const geometry::HeadGeometry head = load_head_config(kShipped);
  const geometry::HeadGeometry design;
  EXPECT_TRUE(head.kinematics.pivot_in_robot.isApprox(design.kinematics.pivot_in_robot));
  EXPECT_TRUE(head.lrf_from_left_camera.isApprox(design.lrf_from_left_camera));
  EXPECT_TRUE(head.lrf_from_right_camera.isApprox(design.lrf_from_right_camera));
  EXPECT_DOUBLE_EQ(head.left_intrinsics.fx(), 540.0);
  EXPECT_DOUBLE_EQ(head.left_intrinsics.focal_length, 0.004);
  EXPECT_DOUBLE_EQ(head.left_intrinsics.scale_x, design.left_intrinsics.scale_x);
  EXPECT_DOUBLE_EQ(head.right_intrinsics.cy, 239.5);
  EXPECT_EQ(head.left_intrinsics.width, 640);
  EXPECT_NEAR(head.kinematics.tilt.max_angle, 75.0 * M_PI / 180.0, 1e-12);
}

TEST(HeadConfigTest, EmbeddedDefaultIsTheShippedFile) {
  std::ifstream in(kShipped);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, default_head_config_yaml());
}

TEST(HeadConfigTest, MissingKeyIsNamed) {
  EXPECT_EQ(error_after(
                "    focal_length: 0.004                   # f (m); s_x = f_x / f (Eq. 10)\n", ""),
            "head.yaml: key 'cameras.left.focal_length': missing (expected a number)");
  EXPECT_EQ(error_after("motors:", "motorz:"), "head.yaml: key 'motors': missing");
}

TEST(HeadConfigTest, WrongTypeIsNamed) {
  EXPECT_EQ(error_after("image_width: 640", "image_width: wide"),
            "head.yaml: key 'cameras.left.image_width': expected an integer");
  EXPECT_EQ(error_after("pivot_in_robot: [0.0, 0.0, 0.40]", "pivot_in_robot: [0.0, 0.40]"),
            "head.yaml: key 'head.pivot_in_robot': expected 3 numbers, got 2");
  EXPECT_EQ(error_after("gear_ratio: 10", "gear_ratio: [10]"),
            "head.yaml: key 'motors.pan.gear_ratio': expected a finite number");
}

TEST(HeadConfigTest, KeysAreMatchedByTheirText) {
  // As yaml-cpp's operator[] matches them: a quoted key is the same key, the first of two equal
  // keys is the one read, and a list used as a key names nothing.
  EXPECT_EQ(error_after("    microsteps: 16\n", "    \"microsteps\": 16\n"), "no error");
  EXPECT_EQ(error_after("    microsteps: 16\n", "    microsteps: -1\n    microsteps: 16\n"),
            "head.yaml: key 'motors.pan.microsteps': expected a number > 0, got -1");
  EXPECT_EQ(error_after("    microsteps: 16\n", "    [microsteps]: 16\n"),
            "head.yaml: key 'motors.pan.microsteps': missing (expected a number)");
}

TEST(HeadConfigTest, NegativeFocalLengthIsNamed) {
  EXPECT_EQ(error_after("focal_length: 0.004", "focal_length: -0.004"),
            "head.yaml: key 'cameras.left.focal_length': expected a number > 0, got -0.004");
  EXPECT_EQ(error_after("data: [540.0", "data: [-540.0"),
            "head.yaml: key 'cameras.left.camera_matrix.data': expected fx = data[0] > 0");
}

TEST(HeadConfigTest, BadValuesAreNamed) {
  EXPECT_EQ(error_after("direction: 1", "direction: 0"),
            "head.yaml: key 'motors.pan.direction': expected 1 or -1");
  EXPECT_EQ(error_after("data: [0, 0, 1,", "data: [0, 0, 2,"),
            "head.yaml: key 'cameras.left.rotation': expected a rotation matrix (orthonormal, "
            "det +1)");
  EXPECT_EQ(error_after("plumb_bob", "equidistant"),
            "head.yaml: key 'cameras.left.distortion_model': expected plumb_bob, got equidistant");
  EXPECT_EQ(error_after("cols: 5", "cols: 4"),
            "head.yaml: key 'cameras.left.distortion_coefficients.cols': expected the length of "
            "data");
}

TEST(HeadConfigTest, UnreadableFilesAreNamed) {
  EXPECT_THROW(load_head_config("/nonexistent/head.yaml"), InputError);
  try {
    parse_head_config("head: [unclosed", "broken.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with("broken.yaml: not valid YAML")) << e.what();
  }
}

TEST(HeadConfigTest, IntrinsicsFileFromCalibrationToolsIsRead) {
  const auto dir = std::filesystem::temp_directory_path() / "osr_head_config_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream info(dir / "left.yaml");  // as written by ROS camera_calibration
    info << "image_width: 640\nimage_height: 480\ncamera_name: left\n"
            "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [600, 0, 330, 0, 601, 250, 0, 0, 1]\n"
            "distortion_model: plumb_bob\n"
            "distortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [-0.2, 0.05, 0, 0, 0]\n"
            "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n";
  }
  std::string text = default_head_config_yaml();
  text = replace_first(text, "    camera_name: left\n", "    intrinsics_file: left.yaml\n");
  const auto head = parse_head_config(text, (dir / "head.yaml").string());
  EXPECT_DOUBLE_EQ(head.left_intrinsics.fx(), 600.0);
  EXPECT_DOUBLE_EQ(head.left_intrinsics.cy, 250.0);
  EXPECT_DOUBLE_EQ(head.left_intrinsics.distortion.k1, -0.2);
  std::filesystem::remove_all(dir);
}

// Issue 18: image_width: 99999999999 projected points "inside" a 1.2-gigapixel image, and a
// folder as the config read "expected a YAML mapping at the top level".
TEST(HeadConfigTest, ImageSizesAreRangeCheckedAndFoldersNamed) {
  EXPECT_EQ(error_after("image_width: 640", "image_width: 99999999999"),
            "head.yaml: key 'cameras.left.image_width': expected an integer in 1 … 100000, got "
            "99999999999");
  EXPECT_EQ(error_after("image_height: 480", "image_height: -480"),
            "head.yaml: key 'cameras.left.image_height': expected an integer in 1 … 100000, got "
            "-480");
  EXPECT_EQ(error_after("image_width: 640", "image_width: 1e3"),
            "head.yaml: key 'cameras.left.image_width': expected an integer");
  const std::string dir = std::filesystem::temp_directory_path().string();
  try {
    load_head_config(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a folder, expected a regular YAML file");
  }
  // An intrinsics_file that names a folder is named the same way, relative to the config.
  std::string text = replace_first(default_head_config_yaml(), "    camera_name: left\n",
                                   "    intrinsics_file: .\n");
  try {
    parse_head_config(text, dir + "/head.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(": is a folder, expected a regular YAML file"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace osr::io
