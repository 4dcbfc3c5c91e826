#pragma once
// The robot's rear monitor, as the chapter shows it in Fig. 18b and 19b: the left camera with
// the detection or track, the hand-eye view, the LRF data from above and the robot's path, in
// one picture per pipeline stage. Plain data in, so any caller (the demo, a replay) can draw it.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace osr::draw {

struct PathPose {
  double x = 0, y = 0, theta = 0;  // odometry frame
};

struct RearMonitorInput {
  std::string title;              // the stage and its outcome
  std::string detail;             // a second line (time, target, counts)
  cv::Mat left;                   // CV_8UC3 BGR, may be empty
  std::optional<cv::Rect2d> box;  // detection or track on `left`
  bool tracking = false;          // draw the box as a track (green) rather than a detection
  cv::Mat hand_eye;               // CV_8UC3 BGR, may be empty
  // Top view in Σr (x forward, y left), m: the last tilt scan's points, the measured object's
  // points among them, the safety scanner's returns.
  std::vector<Eigen::Vector2f> scan_points, object_points, safety_points;
  std::optional<Eigen::Vector2d> target;  // Σr
  Eigen::Vector2d grasp_position{0.45, -0.20};
  double safety_distance_m = 0.8;
  // Path panel, odometry frame: the poses so far and the targets (green collected, red given
  // up, yellow current).
  std::vector<PathPose> path;
  std::vector<Eigen::Vector2d> collected, given_up;
  std::optional<Eigen::Vector2d> current;
};

// A 2×2 monitor of 320×240 panels under a title bar (CV_8UC3).
cv::Mat render_rear_monitor(const RearMonitorInput& in);

}  // namespace osr::draw
