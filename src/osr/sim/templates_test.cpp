#include "osr/sim/templates.hpp"

#include <gtest/gtest.h>

namespace osr::sim {
namespace {

TEST(TemplatesTest, BottleCentredOnABlackBackground) {
  TemplateOptions o;
  o.rotation_step_deg = 90;  // 4 rotations keep the test quick
  const auto images = render_templates(o);
  ASSERT_EQ(images.size(), 12u * 4u * 4u);
  for (const auto& t : images) {
    ASSERT_EQ(t.image.cols, 150);
    ASSERT_EQ(t.image.rows, 110);
    int umin = 1000, umax = -1, vmin = 1000, vmax = -1, lit = 0;
    for (int v = 0; v < t.image.rows; ++v)
      for (int u = 0; u < t.image.cols; ++u)
        if (t.image.at<cv::Vec3b>(v, u) != cv::Vec3b(0, 0, 0)) {
          ++lit;
          umin = std::min(umin, u), umax = std::max(umax, u);
          vmin = std::min(vmin, v), vmax = std::max(vmax, v);
        }
    ASSERT_GT(lit, 100) << t.file_name;
    EXPECT_EQ(t.image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0)) << "background 0";
    // The appearance is centred (± 2 px) and inside the margin.
    EXPECT_NEAR((umin + umax) / 2.0, 74.5, 2.0) << t.file_name;
    EXPECT_NEAR((vmin + vmax) / 2.0, 54.5, 2.0) << t.file_name;
    EXPECT_GE(umin, 1);
    EXPECT_LE(umax, 148);
    EXPECT_LE(t.focal_px, o.focal_px);
  }
}

TEST(TemplatesTest, ChapterSubsetHasThreeKindsPerDepression) {
  TemplateOptions o;
  o.rotation_step_deg = 90;
  o.chapter_subset = true;
  const auto images = render_templates(o);
  ASSERT_EQ(images.size(), 12u * 4u);  // 432 at 10° steps: 12 × 36
  for (const auto& t : images) EXPECT_EQ(t.kind / 3, static_cast<int>(t.depression_deg / 10) - 1);
  o.depressions_deg = {10, 95};
  EXPECT_THROW(render_templates(o), std::invalid_argument);
}

}  // namespace
}  // namespace osr::sim
