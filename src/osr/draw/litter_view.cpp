#include "osr/draw/litter_view.hpp"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "osr/vision/subspace_detector.hpp"

namespace osr::draw {
namespace {

void put_label(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& colour) {
  at.y = std::max(at.y, 10);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.35, colour, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat draw_litter_scene(const cv::Mat& bgr, const std::vector<TruthBox>& truth,
                          const std::vector<vision::ScoredBox>& proposals,
                          const std::vector<vision::LitterDetection>& detections) {
  cv::Mat out = bgr.clone();
  for (const auto& p : proposals) cv::rectangle(out, p.box, cv::Scalar(160, 60, 0), 1);
  for (const auto& t : truth) {
    const cv::Scalar c = t.to_find ? cv::Scalar(0, 220, 0) : cv::Scalar(150, 150, 150);
    cv::rectangle(out, t.box, c, t.to_find ? 2 : 1);
    put_label(out, t.label,
              cv::Point(static_cast<int>(t.box.x), static_cast<int>(t.box.br().y) + 10), c);
  }
  for (const auto& d : detections) {
    bool hit = false;
    for (const auto& t : truth) hit = hit || vision::intersection_over_union(d.box, t.box) >= 0.5;
    const cv::Scalar c = hit ? cv::Scalar(0, 230, 255) : cv::Scalar(0, 0, 255);
    cv::rectangle(out, d.box, c, 1);
    char text[64];
    std::snprintf(text, sizeof text, "%s %.2f", vision::to_string(d.kind), d.confidence);
    put_label(out, text, cv::Point(static_cast<int>(d.box.x), static_cast<int>(d.box.y) - 2), c);
  }
  return out;
}

}  // namespace osr::draw
