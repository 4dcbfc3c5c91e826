#include "osr/draw/geometry_demo_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace osr::draw {

namespace {

const cv::Scalar kGrid(70, 70, 70), kText(230, 230, 230), kBackground(25, 25, 25);

// A colour per bearing, from blue (right, −85°) through green to red (left, +85°).
cv::Scalar bearing_colour(double bearing, double half_field) {
  const double t = std::clamp((bearing + half_field) / (2.0 * half_field), 0.0, 1.0);
  cv::Mat hue(1, 1, CV_8UC3, cv::Scalar(static_cast<int>(120 * (1.0 - t)), 255, 255));
  cv::Mat bgr;
  cv::cvtColor(hue, bgr, cv::COLOR_HSV2BGR);
  const auto c = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

void label(cv::Mat& img, const std::string& text, cv::Point at, double scale = 0.5) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kText, 1, cv::LINE_AA);
}

cv::Mat image_panel(const geometry::CameraIntrinsics& in,
                    const geometry::GeometryDemoResult& result, bool left, double half_field) {
  cv::Mat img(in.height, in.width, CV_8UC3, kBackground);
  for (int x = 0; x < in.width; x += 80) cv::line(img, {x, 0}, {x, in.height}, kGrid);
  for (int y = 0; y < in.height; y += 80) cv::line(img, {0, y}, {in.width, y}, kGrid);
  const cv::Point centre(static_cast<int>(std::lround(in.cx)),
                         static_cast<int>(std::lround(in.cy)));
  cv::drawMarker(img, centre, kText, cv::MARKER_CROSS, 16, 1);
  int hits = 0;
  for (const geometry::DemoBeam& beam : result.beams) {
    const geometry::Projection& p = left ? beam.point.left : beam.point.right;
    if (!p.ok()) continue;
    ++hits;
    cv::circle(img, cv::Point2d(p.pixel.x(), p.pixel.y()), 3,
               bearing_colour(beam.bearing, half_field), cv::FILLED, cv::LINE_AA);
  }
  char line[128];
  std::snprintf(line, sizeof line, "%s camera: %d beams land", left ? "left" : "right", hits);
  label(img, line, {10, 22});
  label(img, "+ principal point", {10, in.height - 12}, 0.45);
  return img;
}

cv::Mat top_view(const geometry::HeadGeometry& head, const geometry::GeometryDemoResult& result,
                 const geometry::GeometryDemoOptions& options, int size, double half_field) {
  cv::Mat img(size, size, CV_8UC3, kBackground);
  const double metres = std::max(1.5, options.range_m * 1.3);
  const double scale = size / (2.0 * metres);  // px per metre; robot x up, y left
  const cv::Point2d origin(size / 2.0, size - 20.0);
  auto to_px = [&](const Eigen::Vector3d& p_robot) {
    return cv::Point2d(origin.x - p_robot.y() * scale, origin.y - p_robot.x() * scale);
  };
  for (double r = 0.5; r <= metres * 1.5; r += 0.5)
    cv::circle(img, origin, static_cast<int>(r * scale), kGrid, 1, cv::LINE_AA);
  // Camera fields of view: rays through the image's left and right edge at mid-height.
  const auto draw_fov = [&](const geometry::CameraIntrinsics& in, const geometry::Transform& t) {
    const geometry::PinholeCamera camera(in);
    const Eigen::Vector3d centre = t.translation();
    for (double u : {-0.5, in.width - 0.5}) {
      const auto ray = camera.back_project({u, in.cy});
      if (!ray) continue;
      cv::line(img, to_px(centre), to_px(centre + t.linear() * (*ray) * metres * 1.4), kGrid, 1,
               cv::LINE_AA);
    }
  };
  draw_fov(head.left_intrinsics, head.robot_from_left_camera(options.angles));
  draw_fov(head.right_intrinsics, head.robot_from_right_camera(options.angles));
  for (const geometry::DemoBeam& beam : result.beams) {
    const bool seen = beam.point.left.ok() || beam.point.right.ok();
    cv::circle(img, to_px(beam.point.robot), seen ? 3 : 1,
               seen ? bearing_colour(beam.bearing, half_field) : kGrid * 2, cv::FILLED,
               cv::LINE_AA);
  }
  cv::drawMarker(img, origin, kText, cv::MARKER_TRIANGLE_UP, 12, 2);
  char line[128];
  std::snprintf(line, sizeof line, "top view (robot frame), scan at %.2f m", options.range_m);
  label(img, line, {10, 22});
  label(img, "rings every 0.5 m; lines: camera fields of view", {10, 44}, 0.45);
  return img;
}

}  // namespace

cv::Mat render_geometry_demo(const geometry::HeadGeometry& head,
                             const geometry::GeometryDemoResult& result,
                             const geometry::GeometryDemoOptions& options) {
  const double half_field = options.field_deg / 2.0 * std::numbers::pi / 180.0;
  const cv::Mat left = image_panel(head.left_intrinsics, result, true, half_field);
  const cv::Mat right = image_panel(head.right_intrinsics, result, false, half_field);
  const int height = std::max(left.rows, right.rows);
  const cv::Mat top = top_view(head, result, options, height, half_field);
  cv::Mat canvas(height, left.cols + right.cols + top.cols + 8, CV_8UC3, cv::Scalar(0, 0, 0));
  left.copyTo(canvas(cv::Rect(0, 0, left.cols, left.rows)));
  right.copyTo(canvas(cv::Rect(left.cols + 4, 0, right.cols, right.rows)));
  top.copyTo(canvas(cv::Rect(left.cols + right.cols + 8, 0, top.cols, top.rows)));
  return canvas;
}

}  // namespace osr::draw
