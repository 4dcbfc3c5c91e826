#pragma once
// For the ros tests: a small simulated head (the default geometry with 160×120 cameras, so a
// stereo pair renders in milliseconds), a folder of each test's own, and reading a file back.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "osr/geometry/pinhole_camera.hpp"
#include "osr/io/head_config.hpp"
#include "osr/sim/simulated_head.hpp"

namespace osr::ros::testing {

inline geometry::HeadGeometry small_head() {
  geometry::HeadGeometry g = io::default_head_geometry();
  g.left_intrinsics = geometry::scaled_to_width(g.left_intrinsics, 160);
  g.right_intrinsics = geometry::scaled_to_width(g.right_intrinsics, 160);
  return g;
}

inline std::unique_ptr<sim::SimulatedHead> small_simulated_head(std::uint64_t seed = 3) {
  sim::SimulatedHeadOptions o;
  o.camera.threads = 1;
  o.seed = seed;
  return std::make_unique<sim::SimulatedHead>(sim::make_street_scene(seed), small_head(),
                                              UrgParameters{}, o);
}

// An empty folder for the running test under the temp directory (suite, name and pid in its
// name, so tests running side by side do not share it).
// `tag` keeps folders of one test apart (the test's own and a suite's master made during it).
inline std::filesystem::path make_test_dir(const std::string& tag = "") {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("osr_" + std::string(info->test_suite_name()) + "_" +
                                     info->name() + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace osr::ros::testing
