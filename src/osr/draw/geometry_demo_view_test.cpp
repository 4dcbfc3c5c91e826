#include "osr/draw/geometry_demo_view.hpp"

#include <gtest/gtest.h>

namespace osr::draw {
namespace {

TEST(GeometryDemoViewTest, ShowsBothImagesAndTheTopView) {
  const geometry::HeadGeometry head;
  const geometry::GeometryDemoResult r = geometry::map_forward_scan(head, UrgParameters{}, {});
  const cv::Mat picture = render_geometry_demo(head, r, {});
  EXPECT_EQ(picture.rows, 480);   // the cameras' height
  EXPECT_GT(picture.cols, 1280);  // two 640-wide images and the top view
  EXPECT_EQ(picture.type(), CV_8UC3);
}

}  // namespace
}  // namespace osr::draw
