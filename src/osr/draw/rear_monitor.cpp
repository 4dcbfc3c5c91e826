#include "osr/draw/rear_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace osr::draw {
namespace {

constexpr int kW = 320, kH = 240, kTitle = 44;
const cv::Scalar kWhite(255, 255, 255), kGrey(150, 150, 150), kGreen(60, 200, 60),
    kYellow(0, 220, 255), kRed(50, 50, 230), kCyan(230, 200, 40), kDark(30, 30, 30);

void label(cv::Mat& panel, const std::string& text) {
  cv::rectangle(panel, {0, 0, panel.cols, 18}, kDark, cv::FILLED);
  cv::putText(panel, text, {6, 13}, cv::FONT_HERSHEY_SIMPLEX, 0.42, kWhite, 1, cv::LINE_AA);
}

cv::Mat image_panel(const cv::Mat& bgr, const std::string& name) {
  cv::Mat panel(kH, kW, CV_8UC3, cv::Scalar(40, 40, 40));
  if (!bgr.empty()) cv::resize(bgr, panel, panel.size(), 0, 0, cv::INTER_AREA);
  if (bgr.empty())
    cv::putText(panel, "no image", {120, 125}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kGrey, 1,
                cv::LINE_AA);
  label(panel, name);
  return panel;
}

// Σr (x forward, y left) → panel pixel: the robot at the bottom centre, `range` m to the top.
struct TopView {
  double scale, ox, oy;
  cv::Point operator()(double x, double y) const {
    return {static_cast<int>(std::lround(ox - y * scale)),
            static_cast<int>(std::lround(oy - x * scale))};
  }
};

cv::Mat lrf_panel(const RearMonitorInput& in) {
  cv::Mat panel(kH, kW, CV_8UC3, cv::Scalar(20, 20, 20));
  const TopView v{(kH - 30) / 3.0, kW / 2.0, kH - 12.0};
  for (double r = 1; r <= 3; ++r)
    cv::circle(panel, v(0, 0), static_cast<int>(r * v.scale), cv::Scalar(60, 60, 60), 1,
               cv::LINE_AA);
  cv::circle(panel, v(0, 0), static_cast<int>(in.safety_distance_m * v.scale),
             cv::Scalar(40, 40, 120), 1, cv::LINE_AA);
  const cv::Rect inside(0, 0, panel.cols, panel.rows);
  for (const auto& p : in.scan_points)
    if (const cv::Point q = v(p.x(), p.y()); inside.contains(q))
      panel.at<cv::Vec3b>(q) = {150, 150, 150};
  for (const auto& p : in.object_points) cv::circle(panel, v(p.x(), p.y()), 1, kYellow, cv::FILLED);
  for (const auto& p : in.safety_points) cv::circle(panel, v(p.x(), p.y()), 2, kRed, cv::FILLED);
  cv::drawMarker(panel, v(in.grasp_position.x(), in.grasp_position.y()), kCyan, cv::MARKER_CROSS,
                 10);
  if (in.target)
    cv::drawMarker(panel, v(in.target->x(), in.target->y()), kGreen, cv::MARKER_TILTED_CROSS, 12,
                   2);
  // The robot: a box with its front.
  cv::rectangle(panel, v(0.35, 0.35), v(-0.35, -0.35), kWhite, 1);
  cv::line(panel, v(0, 0), v(0.45, 0), kWhite, 1);
  label(panel, "LRF from above: scan, object, safety");
  return panel;
}

cv::Mat path_panel(const RearMonitorInput& in) {
  cv::Mat panel(kH, kW, CV_8UC3, cv::Scalar(20, 20, 20));
  // Fit everything known into the panel (odometry frame, x up the panel).
  double xmin = -0.5, xmax = 3.0, ymin = -2.0, ymax = 2.0;
  auto grow = [&](double x, double y) {
    xmin = std::min(xmin, x - 0.3), xmax = std::max(xmax, x + 0.3);
    ymin = std::min(ymin, y - 0.3), ymax = std::max(ymax, y + 0.3);
  };
  for (const auto& p : in.path) grow(p.x, p.y);
  for (const auto& c : in.collected) grow(c.x(), c.y());
  for (const auto& c : in.given_up) grow(c.x(), c.y());
  const double scale = std::min((kH - 30) / (xmax - xmin), (kW - 20) / (ymax - ymin));
  const auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>(kW / 2.0 - (y - (ymin + ymax) / 2) * scale),
                     static_cast<int>(kH - 8 - (x - xmin) * scale));
  };
  for (int g = static_cast<int>(std::ceil(xmin)); g <= xmax; ++g)
    cv::line(panel, px(g, ymin), px(g, ymax), cv::Scalar(45, 45, 45));
  for (std::size_t i = 1; i < in.path.size(); ++i)
    cv::line(panel, px(in.path[i - 1].x, in.path[i - 1].y), px(in.path[i].x, in.path[i].y), kCyan,
             1, cv::LINE_AA);
  for (const auto& c : in.collected) cv::circle(panel, px(c.x(), c.y()), 4, kGreen, cv::FILLED);
  for (const auto& c : in.given_up)
    cv::drawMarker(panel, px(c.x(), c.y()), kRed, cv::MARKER_TILTED_CROSS, 8, 2);
  if (in.current) cv::circle(panel, px(in.current->x(), in.current->y()), 5, kYellow, 2);
  if (!in.path.empty()) {
    const PathPose& p = in.path.back();
    cv::circle(panel, px(p.x, p.y), 5, kWhite, 1);
    cv::arrowedLine(panel, px(p.x, p.y),
                    px(p.x + 0.4 * std::cos(p.theta), p.y + 0.4 * std::sin(p.theta)), kWhite, 1,
                    cv::LINE_AA, 0, 0.3);
  }
  label(panel, "path: collected, given up");
  return panel;
}

}  // namespace

cv::Mat render_rear_monitor(const RearMonitorInput& in) {
  cv::Mat left = image_panel(in.left, "left camera");
  if (in.box && !in.left.empty()) {
    const double sx = static_cast<double>(kW) / in.left.cols,
                 sy = static_cast<double>(kH) / in.left.rows;
    const cv::Rect r(static_cast<int>(in.box->x * sx), static_cast<int>(in.box->y * sy),
                     std::max(2, static_cast<int>(in.box->width * sx)),
                     std::max(2, static_cast<int>(in.box->height * sy)));
    cv::rectangle(left, r, in.tracking ? kGreen : kYellow, 2);
    cv::putText(left, in.tracking ? "track" : "detection", {r.x, std::max(30, r.y - 4)},
                cv::FONT_HERSHEY_SIMPLEX, 0.4, in.tracking ? kGreen : kYellow, 1, cv::LINE_AA);
  }
  cv::Mat hand = image_panel(in.hand_eye, "hand-eye camera (right hand)");
  cv::Mat top, bottom, monitor;
  cv::hconcat(left, hand, top);
  cv::Mat lrf = lrf_panel(in), path = path_panel(in);
  cv::hconcat(lrf, path, bottom);
  cv::Mat title(kTitle, 2 * kW, CV_8UC3, kDark);
  cv::putText(title, in.title, {8, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kWhite, 1, cv::LINE_AA);
  cv::putText(title, in.detail, {8, 37}, cv::FONT_HERSHEY_SIMPLEX, 0.42, kGrey, 1, cv::LINE_AA);
  cv::vconcat(std::vector<cv::Mat>{title, top, bottom}, monitor);
  cv::line(monitor, {kW, kTitle}, {kW, monitor.rows}, kGrey);
  cv::line(monitor, {0, kTitle + kH}, {monitor.cols, kTitle + kH}, kGrey);
  return monitor;
}

}  // namespace osr::draw
