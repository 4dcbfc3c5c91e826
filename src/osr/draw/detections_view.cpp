#include "osr/draw/detections_view.hpp"

#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace osr::draw {

cv::Mat draw_detections(const cv::Mat& gray, const std::vector<vision::Detection>& dets,
                        std::optional<std::size_t> target) {
  cv::Mat out;
  cv::cvtColor(gray, out, cv::COLOR_GRAY2BGR);
  for (std::size_t i = 0; i < dets.size(); ++i) {
    const bool is_target = target && *target == i;
    const cv::Scalar colour = is_target ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 200, 0);
    const cv::Rect box(cvRound(dets[i].box.x), cvRound(dets[i].box.y), cvRound(dets[i].box.width),
                       cvRound(dets[i].box.height));
    cv::rectangle(out, box, colour, is_target ? 3 : 1);
    char label[32];
    std::snprintf(label, sizeof label, "%.2f", dets[i].score);
    cv::putText(out, label, box.tl() + cv::Point(3, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1);
  }
  return out;
}

}  // namespace osr::draw
