#include "osr/draw/quicklook.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "osr/core/label_colour.hpp"

namespace osr::draw {
namespace {

// BGR of a label in the pictures (the RGB of label_rgb).
cv::Scalar label_bgr(std::uint32_t label) {
  const auto c = label_rgb(label);
  return {static_cast<double>(c[2]), static_cast<double>(c[1]), static_cast<double>(c[0])};
}

}  // namespace

cv::Mat quicklook(const cv::Mat& left, const cv::Mat& right, const PointGrid& grid,
                  const sim::SceneTruth& truth) {
  const int h = left.rows;
  cv::Mat l = left.clone(), r = right.clone();
  for (const auto& o : truth.objects) {
    const cv::Scalar c = label_bgr(kLabelObjectBase + o.index);
    for (const auto& [img, box] : {std::pair{&l, o.box_left}, std::pair{&r, o.box_right}}) {
      if (!box) continue;
      cv::rectangle(*img,
                    cv::Rect(static_cast<int>((*box)[0]), static_cast<int>((*box)[1]),
                             static_cast<int>((*box)[2]), static_cast<int>((*box)[3])),
                    c, 1);
      cv::putText(*img, std::to_string(o.index),
                  {static_cast<int>((*box)[0]), std::max(10, static_cast<int>((*box)[1]) - 2)},
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, c, 1);
    }
  }
  cv::Mat top(h, h, CV_8UC3, cv::Scalar(30, 30, 30));
  const double scale = h / 5.0;  // px per metre
  auto to_px = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround(h / 2.0 - y * scale)),
                     static_cast<int>(std::lround(h - x * scale)));
  };
  for (int m = 1; m < 5; ++m)
    cv::line(top, to_px(m, -2.5), to_px(m, 2.5), cv::Scalar(60, 60, 60), 1);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Eigen::Vector3f& p = grid.points[i];
    if (!p.allFinite()) continue;
    const cv::Point q = to_px(p.x(), p.y());
    if (q.x < 0 || q.y < 0 || q.x >= h || q.y >= h) continue;
    const std::uint32_t label = grid.has_labels() ? grid.labels[i] : 0;
    if (label >= kLabelPedestrian) {  // small things drawn larger, to be seen
      const cv::Scalar c = label_bgr(label);
      cv::circle(top, q, 1, c, cv::FILLED);
    } else {
      const cv::Scalar c = label_bgr(label);
      top.at<cv::Vec3b>(q) =
          cv::Vec3b(static_cast<uchar>(c[0]), static_cast<uchar>(c[1]), static_cast<uchar>(c[2]));
    }
  }
  for (const auto& o : truth.objects) {
    const cv::Scalar c = label_bgr(kLabelObjectBase + o.index);
    const Eigen::Vector3d a = o.centre_robot - o.axis_robot * (o.length / 2);
    const Eigen::Vector3d b = o.centre_robot + o.axis_robot * (o.length / 2);
    cv::circle(top, to_px(o.centre_robot.x(), o.centre_robot.y()),
               std::max(2, static_cast<int>(o.length / 2 * scale)), c, 1);
    cv::line(top, to_px(a.x(), a.y()), to_px(b.x(), b.y()), cv::Scalar(255, 255, 255), 1);
  }
  cv::putText(top, "LRF from above (1 m grid)", {6, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(230, 230, 230), 1);
  cv::Mat out;
  cv::hconcat(std::vector<cv::Mat>{l, r, top}, out);
  return out;
}

}  // namespace osr::draw
