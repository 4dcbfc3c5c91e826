#include "osr/sim/templates.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"

namespace osr::sim {
namespace {

TEST(TemplatesTest, BottleCentredOnABlackBackground) {
  TemplateOptions o;
  o.rotation_step_deg = 90;  // 4 rotations and the extreme depressions keep the test quick
  o.depressions_deg = {10, 40};
  const auto images = render_templates(o);
  ASSERT_EQ(images.size(), 12u * 2u * 4u);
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
  EXPECT_THROW(render_templates(o), osr::InvalidOptions);
}

TEST(TemplatesTest, SunlitTemplatesShowTheSameBottleWithSunShading) {
  TemplateOptions o;
  o.rotation_step_deg = 90;
  o.chapter_subset = true;
  const auto overcast = render_templates(o);
  o.sunny = true;
  const auto sunny = render_templates(o);
  ASSERT_EQ(sunny.size(), overcast.size());
  double spread_overcast = 0, spread_sunny = 0;
  for (size_t i = 0; i < sunny.size(); ++i) {
    const cv::Mat a = overcast[i].image != 0, b = sunny[i].image != 0;
    cv::Mat ga, gb;
    cv::cvtColor(a, ga, cv::COLOR_BGR2GRAY);
    cv::cvtColor(b, gb, cv::COLOR_BGR2GRAY);
    // The same silhouette (the light changes shading, not geometry; no cast shadow is kept).
    EXPECT_EQ(cv::boundingRect(ga), cv::boundingRect(gb)) << sunny[i].file_name;
    cv::Scalar mean, sd;
    cv::meanStdDev(overcast[i].image, mean, sd, ga);
    spread_overcast += sd[1];
    cv::meanStdDev(sunny[i].image, mean, sd, gb);
    spread_sunny += sd[1];
  }
  // Direct sun: lit and shaded sides, a wider spread of intensities over the bottle.
  EXPECT_GT(spread_sunny, spread_overcast);
}

// Gray levels of a template (CV_8UC1).
cv::Mat gray_of(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

TEST(TemplatesTest, GroundTemplatesKeepTheFloorAndTheShadowFallsAwayFromTheSun) {
  TemplateOptions o;
  o.rotation_step_deg = 90;
  o.chapter_subset = true;
  o.sunny = true;
  // −135°: the sun behind the camera, on its right; −15°: ahead of it, slightly right.
  o.sun_azimuths_deg = {-135, -15};
  const auto black = render_templates(o);
  o.keep_ground = true;
  const auto ground = render_templates(o);
  ASSERT_EQ(ground.size(), 2u * 12u * 4u);
  ASSERT_EQ(black.size(), ground.size());
  std::vector<double> shadow_row(ground.size(), -1);  // the cast shadow's mean row
  for (size_t i = 0; i < ground.size(); ++i) {
    const cv::Mat bottle = gray_of(black[i].image) > 0;
    // The labels' box is the silhouette's, whatever the background.
    EXPECT_EQ(ground[i].object_box, cv::boundingRect(bottle)) << ground[i].file_name;
    EXPECT_EQ(ground[i].object_box, black[i].object_box);
    const cv::Mat g = gray_of(ground[i].image);
    const cv::Mat floor = ~bottle;
    ASSERT_GT(cv::mean(g, floor)[0], 20) << "the floor is kept: " << ground[i].file_name;
    // The cast shadow: floor pixels far darker than the lit floor.
    const cv::Mat shadow = floor & (g < 0.55 * cv::mean(g, floor)[0]);
    const cv::Moments m = cv::moments(shadow, true);
    if (m.m00 >= 20) shadow_row[i] = m.m01 / m.m00;
  }
  // The same bottle under each sun (azimuth is the outer loop): with the sun ahead its shadow
  // falls toward the camera (lower in the image) than with the sun behind, where the bottle
  // hides most of it.
  const size_t per_sun = ground.size() / 2;
  int ahead_shadowed = 0, lower = 0, compared = 0;
  for (size_t i = 0; i < per_sun; ++i) {
    EXPECT_EQ(ground[i].sun_azimuth_deg, -135);
    EXPECT_EQ(ground[per_sun + i].sun_azimuth_deg, -15);
    const double behind = shadow_row[i], ahead = shadow_row[per_sun + i];
    ahead_shadowed += ahead >= 0;
    if (ahead < 0 || behind < 0) continue;
    ++compared;
    lower += ahead > behind;
  }
  EXPECT_GE(ahead_shadowed, 44);  // of 48 (end-on toward the sun, a bottle casts little)
  EXPECT_GE(lower, compared - 2) << compared;
  o.sunny = false;
  EXPECT_THROW(render_templates(o), osr::InvalidOptions) << "sun azimuths need sun";
}

}  // namespace
}  // namespace osr::sim
