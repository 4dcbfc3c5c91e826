#include "osr/vision/template_cutting.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "osr/core/error.hpp"

namespace osr::vision {

std::string CutOptions::validate() const {
  if (width < 2 || height < 2) return "template size must be ≥ 2 pixels a side";
  if (min_box_side < 1) return "min_box_side must be ≥ 1";
  for (double r : rotations_deg)
    if (!std::isfinite(r) || std::abs(r) > 180) return "rotations must be in [−180°, 180°]";
  return {};
}

namespace {

// The box's content turned by `degrees` about the box centre (taken from the photo around it,
// so no black corners), as an upright crop of the box's size.
cv::Mat rotated_cut(const cv::Mat& gray, const cv::Rect& box, double degrees) {
  if (degrees == 0) return gray(box).clone();
  const cv::Point2f centre(box.x + box.width / 2.0f, box.y + box.height / 2.0f);
  cv::Mat m = cv::getRotationMatrix2D(centre, degrees, 1.0);
  // Shift so that the box lands at the origin of the output.
  m.at<double>(0, 2) -= box.x;
  m.at<double>(1, 2) -= box.y;
  cv::Mat out;
  cv::warpAffine(gray, out, m, box.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
  return out;
}

}  // namespace

std::vector<cv::Mat> cut_templates(const cv::Mat& gray, const std::vector<cv::Rect>& boxes,
                                   const CutOptions& options) {
  require_valid(options, "cut_templates");
  OSR_CHECK(gray.type() == CV_8UC1, "cut_templates: the image must be 8-bit grayscale");
  std::vector<cv::Mat> out;
  std::vector<double> turns = {0.0};
  turns.insert(turns.end(), options.rotations_deg.begin(), options.rotations_deg.end());
  for (const cv::Rect& raw : boxes) {
    const cv::Rect box = raw & cv::Rect(0, 0, gray.cols, gray.rows);
    if (box.width < options.min_box_side || box.height < options.min_box_side) continue;
    for (double deg : turns) {
      cv::Mat cut = rotated_cut(gray, box, deg);
      if (cut.rows > cut.cols) cv::rotate(cut, cut, cv::ROTATE_90_CLOCKWISE);
      cv::Mat aligned;
      cv::resize(cut, aligned, cv::Size(options.width, options.height), 0, 0, cv::INTER_AREA);
      out.push_back(aligned);
      if (options.half_turn) {
        cv::Mat t;
        cv::rotate(aligned, t, cv::ROTATE_180);
        out.push_back(t);
      }
      if (options.mirror) {
        cv::Mat m;
        cv::flip(aligned, m, 1);
        out.push_back(m);
        if (options.half_turn) {
          cv::Mat t;
          cv::rotate(m, t, cv::ROTATE_180);
          out.push_back(t);
        }
      }
    }
  }
  return out;
}

}  // namespace osr::vision
