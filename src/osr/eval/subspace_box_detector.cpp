#include "osr/eval/subspace_box_detector.hpp"

#include <memory>
#include <opencv2/imgproc.hpp>

namespace osr::eval {

vision::BoxDetector subspace_box_detector(const vision::EigenModel& model, cv::Size frame_size,
                                          const vision::DetectorOptions& options) {
  // std::function must be copyable and the detector is move-only: the copies share one.
  auto detector = std::make_shared<vision::SubspaceDetector>(model, frame_size, options);
  auto gray = std::make_shared<cv::Mat>();
  return [detector, gray](const cv::Mat& bgr) {
    cv::cvtColor(bgr, *gray, cv::COLOR_BGR2GRAY);
    std::vector<cv::Rect2d> boxes;
    for (const vision::Detection& d : detector->detect(*gray)) boxes.push_back(d.box);
    return boxes;
  };
}

}  // namespace osr::eval
