// osr stereo (issue 13): the disparity PNG and cloud of a real pair, and one-line errors.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_util.hpp"

namespace osr {
namespace {

using testing::run_osr;
const std::string kTsukuba = std::string(OSR_SHARED_DIR) + "/data/stereo/tsukuba/";
const std::string kPhoto =
    std::string(OSR_SHARED_DIR) +
    "/data/bottles/images/20240511_084914_jpg.rf.8f4c4e52ebd6a06d85aa1dedb69270ef.jpg";
const std::string kPair =
    "--left " + kTsukuba + "tsukuba_l.png --right " + kTsukuba + "tsukuba_r.png";

// The pair and photo live in ../shared/data beside the project; a checkout without it skips.
bool have_shared_data() {
  return std::filesystem::exists(kTsukuba + "tsukuba_l.png") && std::filesystem::exists(kPhoto);
}

TEST(StereoCliTest, TsukubaGivesADisparityPngAndACloud) {
  if (!have_shared_data()) GTEST_SKIP() << "shared data missing: " << kTsukuba;
  const std::string dir = ::testing::TempDir() + "osr_stereo_cli/";
  std::filesystem::create_directories(dir);
  const auto r = run_osr("stereo " + kPair + " --rectified --max-disparity 15 --out " + dir +
                         "d.png --ply " + dir + "p.ply --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["coverage"].get<double>(), 0.8);
  EXPECT_GT(j["points"].get<int>(), 80000);
  EXPECT_GT(std::filesystem::file_size(dir + "d.png"), 1000u);
  EXPECT_GT(std::filesystem::file_size(dir + "p.ply"), 80000u * 15);
}

TEST(StereoCliTest, BadInputIsOneLineAndExitOne) {
  if (!have_shared_data()) GTEST_SKIP() << "shared data missing: " << kTsukuba;
  const std::string out = ::testing::TempDir() + "osr_stereo_never.png";
  std::filesystem::remove(out);
  const std::string other = " --right " + std::string(OSR_SOURCE_DIR) + "/README.md";
  for (const std::string& args :
       {"stereo " + kPair + " --out " + out,  // 384×288 against the 640×480 calibration
        "stereo " + kPair + " --rectified --max-disparity 384 --out " + out,
        "stereo --left " + kTsukuba + "tsukuba_l.png --right " + kPhoto + " --rectified --out " +
            out,  // 384×288 beside 320×320
        "stereo --left " + kTsukuba + "missing.png" + other}) {
    const auto r = run_osr(args);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace osr
