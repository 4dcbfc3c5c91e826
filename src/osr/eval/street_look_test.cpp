#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "osr/eval/detect_cascade.hpp"
#include "osr/eval/sim_real_montage.hpp"

namespace osr::eval {
namespace {

namespace fs = std::filesystem;

TEST(StreetLookTest, TagNamesWhatDiffersFromThePlainStreet) {
  EXPECT_EQ(StreetLook{}.tag(), "");
  EXPECT_EQ((StreetLook{0.5, false}.tag()), "_worn0.5");
  EXPECT_EQ((StreetLook{0.0, true}.tag()), "_rough");
  EXPECT_EQ((StreetLook{1.0, true}.tag()), "_worn1_rough");
  EXPECT_FALSE((StreetLook{1.5, false}.validate().empty()));
}

// The worn street is cached beside the plain one, not over it, and read back as rendered; its
// litter stands where the plain street's does, and looks different.
TEST(StreetLookTest, WornScenesAreCachedUnderTheirOwnNames) {
  const std::string dir =
      (fs::temp_directory_path() / ("osr_street_look_" + std::to_string(getpid()))).string();
  fs::remove_all(dir);
  const StreetLook worn{1.0, false};
  const LabelledScene plain = labelled_street_scene(7, dir);
  const LabelledScene a = labelled_street_scene(7, dir, worn);
  EXPECT_TRUE(fs::exists(dir + "/street_7.png"));
  EXPECT_TRUE(fs::exists(dir + "/street_7_worn1.png"));
  const LabelledScene b = labelled_street_scene(7, dir, worn);  // from the cache
  EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a.bgr, plain.bgr, cv::NORM_L1), 0);
  ASSERT_EQ(a.litter.size(), plain.litter.size());
  for (std::size_t i = 0; i < a.litter.size(); ++i)
    EXPECT_LT((a.litter[i].centre_robot - plain.litter[i].centre_robot).head<2>().norm(), 1e-9);
  fs::remove_all(dir);
}

// With a look the montage gains a row: the same objects, worn.
TEST(StreetLookTest, MontageShowsTheWornObjectsBelowThePlainOnes) {
  MontageOptions o;
  o.per_row = 1;
  o.side = 32;
  const cv::Mat plain = sim_vs_real_montage({}, o);
  o.look = {1.0, false};
  const cv::Mat worn = sim_vs_real_montage({}, o);
  EXPECT_EQ(plain.rows, 2 * (32 + 4) + 4);
  EXPECT_EQ(worn.rows, 3 * (32 + 4) + 4);
  // The first rows are the same crop; the second row of `worn` is another.
  const cv::Rect first(plain.cols - 36, 4, 32, 32), second(plain.cols - 36, 40, 32, 32);
  EXPECT_EQ(cv::norm(plain(first), worn(first), cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(worn(first), worn(second), cv::NORM_L1), 0);
}

}  // namespace
}  // namespace osr::eval
