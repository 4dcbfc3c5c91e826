#include "osr/draw/track_view.hpp"

#include <opencv2/imgproc.hpp>
#include <string>

namespace osr::draw {

cv::Mat draw_track_frame(const cv::Mat& bgr, const vision::LoopFrame& f) {
  cv::Mat out = bgr.clone();
  const cv::Scalar colour = f.state == vision::LoopState::kTrack     ? cv::Scalar(0, 220, 0)
                            : f.state == vision::LoopState::kConfirm ? cv::Scalar(0, 220, 255)
                                                                     : cv::Scalar(0, 0, 255);
  if (f.box) {
    cv::rectangle(out, cv::Rect(*f.box), colour, 2);
    std::string id = "#";
    id += std::to_string(f.id);
    cv::putText(out, id, cv::Point(f.box->tl()) + cv::Point(0, -4), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                colour, 1, cv::LINE_AA);
  }
  std::string label = std::to_string(f.index) + " " + vision::to_string(f.state);
  if (f.loss != vision::LossReason::kNone) label += std::string(" (") + to_string(f.loss) + ")";
  cv::putText(out, label, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6, colour, 2, cv::LINE_AA);
  return out;
}

}  // namespace osr::draw
