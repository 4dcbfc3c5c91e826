#include "osr/eval/subspace_box_detector.hpp"

#include <map>
#include <memory>
#include <opencv2/imgproc.hpp>

namespace osr::eval {

vision::BoxDetector subspace_box_detector(const vision::EigenModel& model, cv::Size frame_size,
                                          const vision::DetectorOptions& options) {
  // One detector per image size the loop hands over (the frame, and while tracking the three
  // region sizes), made on first use; std::function must be copyable, so the copies share them.
  struct Detectors {
    vision::EigenModel model;
    vision::DetectorOptions options;
    std::map<std::pair<int, int>, std::unique_ptr<vision::SubspaceDetector>> by_size;
    cv::Mat gray;
  };
  auto d = std::make_shared<Detectors>(Detectors{model, options, {}, {}});
  d->by_size[{frame_size.width, frame_size.height}] =
      std::make_unique<vision::SubspaceDetector>(model, frame_size, options);
  return [d](const cv::Mat& bgr) {
    std::vector<cv::Rect2d> boxes;
    if (bgr.cols < d->model.width || bgr.rows < d->model.height) return boxes;
    auto& detector = d->by_size[{bgr.cols, bgr.rows}];
    if (!detector)
      detector = std::make_unique<vision::SubspaceDetector>(d->model, bgr.size(), d->options);
    cv::cvtColor(bgr, d->gray, cv::COLOR_BGR2GRAY);
    for (const vision::Detection& x : detector->detect(d->gray)) boxes.push_back(x.box);
    return boxes;
  };
}

}  // namespace osr::eval
