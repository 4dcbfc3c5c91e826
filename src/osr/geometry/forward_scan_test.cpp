#include "osr/geometry/forward_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace osr::geometry {
namespace {

TEST(GeometryDemoTest, ForwardScanLandsWhereTheCamerasLook) {
  const HeadGeometry head;
  const UrgParameters urg;
  const GeometryDemoResult r = map_forward_scan(head, urg, {});
  ASSERT_EQ(r.beams.size(), 485u);  // 384 ± 242
  // Half the horizontal field of view is atan(320/540) = 30.65°; a camera 0.06 m off the LRF
  // sees a point at 1 m up to a bearing where atan((sinθ ∓ 0.06)/cosθ) = 30.65°. About
  // 2 × 30.65° / 0.3516° ≈ 174 beams each.
  EXPECT_NEAR(r.left_hits, 174, 4);
  EXPECT_NEAR(r.right_hits, 174, 4);
  EXPECT_LT(r.both_hits, r.left_hits);
  for (const DemoBeam& b : r.beams) {
    if (!b.point.left.ok()) continue;
    EXPECT_NEAR(b.point.left.pixel.y(), 239.5, 1e-9);  // scan plane holds both optical centres
    EXPECT_LT(std::abs(b.bearing), 0.7);
  }
}

}  // namespace
}  // namespace osr::geometry
