#include "osr/eval/head_run.hpp"

#include "osr/eval/subspace_box_detector.hpp"

namespace osr::eval {

head::HeadRunReport run_on_head(head::SensorHead& head, const HeadRunRequest& request) {
  require_valid(request.run, "run_on_head");
  head::FrameDetector detect;
  if (request.model) {
    const geometry::CameraIntrinsics& in = head.geometry().left_intrinsics;
    vision::BoxDetector boxes =
        subspace_box_detector(*request.model, cv::Size(in.width, in.height));
    detect = [boxes](const head::StereoFrame& frame, int index) {
      std::vector<head::RunDetection> out;
      for (const cv::Rect2d& box : boxes(frame.left)) out.push_back({index, box});
      return out;
    };
  }
  return head::run_head(head, request.run, detect);
}

nlohmann::json to_json(const head::HeadRunReport& r) {
  nlohmann::json faults = nlohmann::json::array();
  for (const head::FaultReport& f : r.faults)
    faults.push_back(
        {{"source", head::to_string(f.source)}, {"detail", f.detail}, {"recovered", f.recovered}});
  nlohmann::json detections = nlohmann::json::array();
  for (const head::RunDetection& d : r.detections)
    detections.push_back(
        {{"frame", d.frame}, {"box", {d.box.x, d.box.y, d.box.width, d.box.height}}});
  return {{"frames", r.frames}, {"scans", r.scans},         {"tilt_scans", r.tilt_scans},
          {"faults", faults},   {"detections", detections}, {"stopped_by", r.stopped_by}};
}

}  // namespace osr::eval
