#include "osr/draw/scan_views.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "osr/core/label_colour.hpp"

namespace osr::draw {

cv::Mat draw_scan_views(const PointGrid& grid, const cloud::ScanMeasurement& m) {
  constexpr int kPanel = 600, kMargin = 20;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
  for (const auto& p : grid.points) {
    if (!p.allFinite()) continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  cv::Mat image(kPanel, 2 * kPanel, CV_8UC3, cv::Scalar(30, 30, 30));
  cv::line(image, {kPanel, 0}, {kPanel, kPanel}, cv::Scalar(200, 200, 200));
  cv::putText(image, "top (x right, y up)", {8, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              {220, 220, 220});
  cv::putText(image, "side (x right, z up)", {kPanel + 8, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              {220, 220, 220});
  if (lo.x() <= hi.x()) {
    const float span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z(), 1e-3f});
    const float scale = (kPanel - 2 * kMargin) / span;
    auto top = [&](const Eigen::Vector3d& p) {
      return cv::Point(kMargin + static_cast<int>((p.x() - lo.x()) * scale),
                       kPanel - kMargin - static_cast<int>((p.y() - lo.y()) * scale));
    };
    auto side = [&](const Eigen::Vector3d& p) {
      return cv::Point(kPanel + kMargin + static_cast<int>((p.x() - lo.x()) * scale),
                       kPanel - kMargin - static_cast<int>((p.z() - lo.z()) * scale));
    };
    for (std::size_t k = 0; k < grid.size(); ++k) {
      if (!grid.points[k].allFinite()) continue;
      const auto c = label_rgb(m.labels.empty() ? 0 : m.labels[k]);
      const cv::Vec3b bgr(c[2], c[1], c[0]);
      const Eigen::Vector3d p = grid.points[k].cast<double>();
      for (const cv::Point& q : {top(p), side(p)}) {
        if (q.x >= 0 && q.y >= 0 && q.x < image.cols && q.y < image.rows)
          image.at<cv::Vec3b>(q) = bgr;
      }
    }
    for (const auto& o : m.objects) {
      const Eigen::Vector3d a = o.posture.center - 0.5 * o.posture.length * o.posture.axis;
      const Eigen::Vector3d b = o.posture.center + 0.5 * o.posture.length * o.posture.axis;
      cv::line(image, top(a), top(b), {255, 255, 255}, 1);
      cv::line(image, side(a), side(b), {255, 255, 255}, 1);
      cv::circle(image, top(o.posture.center), 3, {255, 255, 255}, -1);
      cv::circle(image, side(o.posture.center), 3, {255, 255, 255}, -1);
    }
  }
  return image;
}

}  // namespace osr::draw
